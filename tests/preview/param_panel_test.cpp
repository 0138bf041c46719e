// The parameter panel (issue 13): every parameter a refusal can name is changeable from the
// class view, by keys and by the same calls the mouse makes.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "preview/controller.h"
#include "solver/base/utf8.h"
#include "solver/cli/walk_options.h"
#include "solver/model/state_machine.h"

using namespace preview;

namespace {
ViewState stick() {
  walk::WalkOptions options;
  options.figure = "stick";
  return ViewState{Session(walk::make_walk_spec(options))};
}
double value_of(const ViewState& state, const char* name) {
  return walk::written_value(*walk::find_param(name), state.session.spec().params);
}
void select(ViewState& state, const char* name) {
  press(state, "e");
  while (std::string(state.params.spec().name) != name) press(state, "tab");
}
}  // namespace

TEST_CASE("Tab visits every parameter of param_specs(), c1, c2 and the fall's included",
          "[params]") {
  ViewState state = stick();
  press(state, "e");
  std::set<std::string> seen;
  for (size_t i = 0; i < walk::param_specs().size(); ++i) {
    seen.insert(state.params.spec().name);
    press(state, "tab");
  }
  CHECK(seen.size() == walk::param_specs().size());
  for (const char* name : {"c1", "c2", "body_mass", "leg_mass", "gravity", "dt", "theta1"}) {
    CHECK(seen.count(name) == 1);
  }
  CHECK(state.params.selected == 0);  // round again
}

TEST_CASE("with the panel open + and - step the selected parameter, and typing sets it",
          "[params]") {
  ViewState state = stick();
  select(state, "c2");
  const double c2 = value_of(state, "c2");
  const double zoom = state.camera.zoom;
  press(state, "-");
  CHECK(value_of(state, "c2") == Approx(c2 - nudge_step(*walk::find_param("c2"))));
  CHECK(state.camera.zoom == zoom);  // not a zoom while the panel is open
  // Typed: Enter starts, digits (the figure keys 1-4 too) and '-' are the value, Enter sets.
  select(state, "c1");
  for (const char* key : {"enter", "-", "2", "0", "backspace", "5", "enter"}) press(state, key);
  CHECK(value_of(state, "c1") == Approx(-25));
  CHECK(state.session.spec().figure == walk::FigureKind::Stick);  // "4" did not switch figure
  CHECK(state.notice == "c1 = -25 deg/s");
}

TEST_CASE("a typed value out of range is refused with the allowed range, and Esc cancels",
          "[params]") {
  ViewState state = stick();
  select(state, "theta1");
  const double theta1 = value_of(state, "theta1");
  for (const char* key : {"enter", "9", "5", "enter"}) press(state, key);
  CHECK(value_of(state, "theta1") == theta1);
  CHECK(state.notice.rfind("refused: ", 0) == 0);
  CHECK(state.notice.find("(0, 90)") != std::string::npos);
  for (const char* key : {"enter", "3", "esc"}) press(state, key);
  CHECK_FALSE(state.params.typing);
  CHECK(value_of(state, "theta1") == theta1);
  CHECK_FALSE(state.requests.quit);  // Esc ended the typing, not the program
}

TEST_CASE("N from the panel keeps N·dt, as F5/F6 do", "[params]") {
  ViewState state = stick();
  select(state, "N");
  const auto& p = state.session.spec().params;
  const double duration = p.N * p.dt;
  press(state, "+");
  CHECK(state.session.spec().params.N == 30);
  CHECK(state.session.spec().params.N * state.session.spec().params.dt == Approx(duration));
}

namespace {
// The stick person's walk in this gait with one parameter (or the fall model) changed.
walk::Timeline changed_walk(walk::Gait gait, const walk::ParamSpec* spec) {
  walk::WalkSpec spec_of_walk;
  spec_of_walk.figure = walk::FigureKind::Stick;
  spec_of_walk.params = walk::default_params(spec_of_walk.figure);
  spec_of_walk.gait = gait;
  spec_of_walk.steps = 2;
  if (spec == nullptr) {
    spec_of_walk.fall = walk::FallModel::Pendulum;
  } else if (std::string_view(spec->name) != "c0") {  // c0 is exactly 90°: nothing to change
    // One step of the panel, down where the range allows (c2 + 50°/s² tips the fall back).
    const double value = walk::written_value(*spec, spec_of_walk.params);
    const double step = nudge_step(*spec);
    walk::set_param(spec_of_walk.params, spec->name,
                    value - step >= spec->lo ? value - step : value + step, "test");
  }
  return walk::solve_walk(spec_of_walk);
}

bool same_frames(const walk::Timeline& a, const walk::Timeline& b) {
  if (a.frames.size() != b.frames.size()) return false;
  for (size_t i = 0; i < a.frames.size(); ++i) {
    for (int j = 0; j < walk::kJointCount; ++j) {
      const auto joint = static_cast<walk::Joint>(j);
      if (walk::at(a.frames[i].joints, joint) != walk::at(b.frames[i].joints, joint)) return false;
    }
  }
  return true;
}
}  // namespace

TEST_CASE("a parameter the gait does not use changes nothing, and the notice says so", "[params]") {
  for (const walk::Gait gait : {walk::Gait::Seed, walk::Gait::Natural}) {
    const walk::Timeline standard = changed_walk(gait, walk::find_param("c0"));
    int unused = 0;
    for (const walk::ParamSpec& spec : walk::param_specs()) {
      if (gait_uses(spec.name, gait)) continue;
      INFO(walk::gait_name(gait) << ": " << spec.name);
      CHECK(same_frames(changed_walk(gait, &spec), standard));
      ++unused;
    }
    if (!gait_uses("fall", gait)) CHECK(same_frames(changed_walk(gait, nullptr), standard));
    CHECK(unused >= 4);
  }
  // And those it does use move the figure (θ₁ in the seed's walk, the pace in a natural one).
  CHECK_FALSE(same_frames(changed_walk(walk::Gait::Seed, walk::find_param("theta1")),
                          changed_walk(walk::Gait::Seed, walk::find_param("c0"))));
  CHECK_FALSE(same_frames(changed_walk(walk::Gait::Natural, walk::find_param("froude")),
                          changed_walk(walk::Gait::Natural, walk::find_param("c0"))));

  // F2 in a natural walk: θ₁ is the seed's, so the notice says the walk does not use it.
  ViewState state = stick();
  press(state, "g");
  REQUIRE(state.session.spec().gait == walk::Gait::Natural);
  press(state, "f2");
  CHECK(state.notice.find("does not use it") != std::string::npos);
  CHECK(state.notice.find("froude") != std::string::npos);
  press(state, "f7");
  CHECK(state.notice.find("does not use it") != std::string::npos);
  // Its own parameters say nothing more.
  select(state, "froude");
  press(state, "+");
  CHECK(state.notice.find("does not use") == std::string::npos);
  CHECK(state.notice.rfind("froude = ", 0) == 0);
}

TEST_CASE("every row's value starts in one column, for every parameter of every figure",
          "[params]") {
  // shoulder_width's and sv_threshold's values started one column right of the others':
  // the name and a right-aligned value shared 17 columns, which those names and values
  // overran. Columns are characters (code points): the font is monospaced.
  const auto column_of_value = [](const std::string& row, std::string_view name,
                                  const std::string& value) {
    const size_t at = row.find(value, row.find(name) + name.size());
    return at == std::string::npos ? -1
                                   : static_cast<int>(walk::code_point_count(row.substr(0, at)));
  };
  // The longest name, "shoulder_width", after the mark's two columns, and one space.
  CHECK(param_value_column() == 2 + 14 + 1);
  for (const char* figure : {"monster", "monster2", "snowman", "stick"}) {
    walk::WalkOptions options;
    options.figure = figure;
    ViewState state{Session(walk::make_walk_spec(options))};
    const walk::Params& params = state.session.spec().params;
    for (int i = 0; i < state.params.count(); ++i) {
      const walk::ParamSpec& spec = walk::param_specs()[static_cast<size_t>(i)];
      const std::string value = walk::format_number(walk::written_value(spec, params), 4);
      INFO(figure << ": " << spec.name);
      const std::string row = param_row(state.params, i, params);
      CHECK(column_of_value(row, spec.name, value) == param_value_column());
      CHECK(walk::code_point_count(row.substr(0, row.find(spec.name))) == 2);
      // The unit follows the value; the row fits the panel's 27 columns of text.
      CHECK(row.substr(row.size() - shown_unit(spec.unit).size()) == shown_unit(spec.unit));
      CHECK(walk::code_point_count(row) <= 27);
      // Selected (the arrow's one character and a space) and while typing, the same column.
      state.params.select(i);
      CHECK(column_of_value(param_row(state.params, i, params), spec.name, value) ==
            param_value_column());
      state.params.typing = "12";
      CHECK(column_of_value(param_row(state.params, i, params), spec.name, "12_") ==
            param_value_column());
      state.params.typing.reset();
      state.params.select(0);
    }
  }
  CHECK(shown_unit("deg/s^2") == "\u00b0/s\u00b2");
  CHECK(shown_unit("m") == "m");
}
