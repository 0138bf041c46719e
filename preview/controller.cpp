#include "preview/controller.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "preview/keys.h"
#include "solver/base/input_error.h"

namespace preview {

namespace {

// Why b has nothing to show beside the walk, nor m another mode to switch to.
std::string companion_refusal(const Session& session) {
  return session.companion_name() + " cannot walk with these parameters (" +
         session.companion_refused() + ")";
}

// After a change: a walk nothing can be drawn beside leaves b's side by side with nothing
// to compare, so it closes, and the notice says why (not a copy under the other's title).
void drop_lone_compare(ViewState& state) {
  if (!state.compare || state.session.companion_refused().empty()) return;
  state.compare = false;
  state.notice += "; b off: " + companion_refusal(state.session);
}

// A change of the walk: solve and keep the player at the same place in it; or, when the
// solver refuses, its reason (the last good walk stays).
std::optional<std::string> try_change(ViewState& state,
                                      const std::function<void(walk::WalkSpec&)>& edit) {
  const walk::Timeline before = state.timeline();
  if (auto refused = state.session.change(edit)) return refused;
  state.player.follow(before, state.timeline());
  return std::nullopt;
}

// The same, saying on screen what changed, or why not.
void change_walk(ViewState& state, const std::function<void(walk::WalkSpec&)>& edit,
                 const std::string& what) {
  const auto refused = try_change(state, edit);
  state.notice = refused ? "refused: " + *refused : what;
  if (!refused) drop_lone_compare(state);
}

// A change of one parameter (or the fall model): said so, and when the walk's gait does
// not read it, that too, since nothing on screen moves.
void change_param(ViewState& state, std::string_view name,
                  const std::function<void(walk::WalkSpec&)>& edit, const std::string& what) {
  change_walk(state, edit, what + unused_note(name, state.session.spec().gait));
}

// What a figure switch keeps: every parameter the class has changed from the old figure's
// defaults (with the keys, or --set at the start), put on the new figure's defaults.
struct CarriedParams {
  walk::Params params;
  std::string names;  // "theta1, N", or empty when nothing was changed
};

// In written units with a little slack: +5° then −5° is back where it was.
bool same_written(const walk::ParamSpec& spec, const walk::Params& a, const walk::Params& b) {
  const double value = walk::written_value(spec, a);
  const double standard = walk::written_value(spec, b);
  return std::abs(value - standard) <= 1e-9 * std::max(1.0, std::abs(standard));
}

CarriedParams carry_params(const walk::WalkSpec& current, walk::FigureKind figure) {
  const walk::Params old_defaults = walk::default_params(current.figure);
  CarriedParams carried{walk::default_params(figure), ""};
  for (const walk::ParamSpec& spec : walk::param_specs()) {
    if (same_written(spec, current.params, old_defaults)) continue;
    spec.set(carried.params, spec.get(current.params));
    carried.names += (carried.names.empty() ? "" : ", ") + std::string(spec.name);
  }
  return carried;
}

std::string param_label(const walk::ParamSpec& spec, double value) {
  return std::string(spec.name) + " = " + walk::format_number(value) + " " + spec.unit;
}

}  // namespace

// A parameter moved by `delta` in its written unit (degrees, metres, frames), checked
// by the solver's own table so the reason names the allowed range.
void nudge_param(ViewState& state, const char* name, const char* label, double delta) {
  const walk::ParamSpec* spec = walk::find_param(name);
  const double value = walk::written_value(*spec, state.session.spec().params) + delta;
  const bool angle = spec->angle;
  change_param(
      state, name, [&](walk::WalkSpec& s) { walk::set_param(s.params, name, value, "key"); },
      std::string(label) + " = " + walk::format_number(value) +
          (angle ? "\u00b0" : std::string(" ") + spec->unit));
}

// N ± delta frames a state over the same time: dt = N·dt / N′, so the fall reaches the same
// α₁ and every step stays within reach — only the resolution changes (a bare N − 5 at the
// defaults shortened the fall to 0.4 s and was refused as out of reach, for every figure).
void change_frames(ViewState& state, int delta) {
  // A natural walk has no N frames a state (its phases last what its pace makes them), so
  // "the same 0.5 s a state" would not be true of it, and its dt alone would change: said
  // instead of done.
  if (state.session.spec().gait == walk::Gait::Natural) {
    state.notice = "N is the seed's frames a state; a natural walk's frames are dt apart (e: dt)";
    return;
  }
  const walk::Params& p = state.session.spec().params;
  const int frames = p.N + delta;
  const double duration = p.N * p.dt;
  const double dt = duration / frames;
  change_param(
      state, "N",
      [&](walk::WalkSpec& s) {
        walk::set_param(s.params, "N", frames, "key");
        walk::set_param(s.params, "dt", dt, "key");
      },
      "N = " + std::to_string(frames) + ", dt = " + walk::format_number(dt, 4) + " s (the same " +
          walk::format_number(duration, 4) + " s a state)");
}

// The class compares figures walking the same way: the changed parameters go along. If the
// new figure cannot walk with them (a step beyond its shorter legs' reach, say), it starts
// from its own defaults, and the notice says which parameters did not fit and why.
void switch_figure(ViewState& state, walk::FigureKind figure) {
  const std::string what = "figure " + std::string(walk::figure_name(figure));
  const CarriedParams carried = carry_params(state.session.spec(), figure);
  std::string refusal;
  if (!carried.names.empty()) {
    const auto refused = try_change(state, [&](walk::WalkSpec& s) {
      s.figure = figure;
      s.params = carried.params;
    });
    if (!refused) {
      state.notice = what + ", keeping " + carried.names;
      drop_lone_compare(state);
      return;
    }
    refusal = *refused;
  }
  change_walk(
      state,
      [figure](walk::WalkSpec& s) {
        s.figure = figure;
        s.params = walk::default_params(figure);
      },
      refusal.empty() ? what
                      : what + " with its own defaults (" + carried.names +
                            " did not fit it: " + refusal + ")");
}

void toggle_ik_mode(ViewState& state) {
  // A natural walk has no seed mode (walk-solve refuses it): its "seed" timeline is the
  // seed's walk shown beside it by b, which m put in its place under "IK mode seed".
  if (state.session.spec().gait == walk::Gait::Natural) {
    state.notice =
        "m: a natural walk solves its feet exactly, a planted foot must not slide (b: the "
        "seed's walk beside it)";
    return;
  }
  if (!state.session.companion_refused().empty()) {
    state.notice = "m: " + companion_refusal(state.session);
    return;
  }
  const bool exact = state.session.spec().ik == walk::IkMode::Exact;
  state.session.set_ik_mode(exact ? walk::IkMode::Seed : walk::IkMode::Exact);
  state.notice = std::string("IK mode ") + walk::ik_mode_name(state.session.spec().ik);
}

void toggle_compare(ViewState& state) {
  if (!state.compare && !state.session.companion_refused().empty()) {
    state.notice = "b: " + companion_refusal(state.session);
    return;
  }
  state.compare = !state.compare;
}

void toggle_gait(ViewState& state) {
  // The natural gait needs exact IK and two steps at least (a first and a closing one).
  const bool natural = state.session.spec().gait == walk::Gait::Natural;
  change_walk(
      state,
      [natural](walk::WalkSpec& s) {
        s.gait = natural ? walk::Gait::Seed : walk::Gait::Natural;
        s.ik = walk::IkMode::Exact;
        if (!natural) s.steps = std::max(s.steps, 2);
      },
      natural ? "gait seed: the paper's four states"
              : "gait natural: a person's walk (b: beside the seed's)");
}

void toggle_fall(ViewState& state) {
  const bool quadratic = state.session.spec().fall == walk::FallModel::Quadratic;
  const auto next = quadratic ? walk::FallModel::Pendulum : walk::FallModel::Quadratic;
  change_param(
      state, "fall", [next](walk::WalkSpec& s) { s.fall = next; },
      std::string("fall ") + walk::fall_model_name(next));
}

void zoom(ViewState& state, int direction) {
  if (state.params.open) {
    step_param(state, state.params.selected, direction);
  } else {
    state.camera.zoom_by(direction > 0 ? 1.15 : 1 / 1.15);
  }
}

void start_typing(ViewState& state) {
  state.params.open = true;
  state.params.typing = "";
  state.notice = std::string("type ") + state.params.spec().name + " in " +
                 state.params.spec().unit + ", allowed " + walk::range_text(state.params.spec()) +
                 "; Enter sets it, Esc cancels";
}

void step_param(ViewState& state, int index, int direction) {
  state.params.select(index);
  const walk::ParamSpec& spec = state.params.spec();
  if (spec.integer && std::string_view(spec.name) == "N") {
    change_frames(state, direction * static_cast<int>(nudge_step(spec)));  // as F5/F6
    return;
  }
  const double value =
      walk::written_value(spec, state.session.spec().params) + direction * nudge_step(spec);
  change_param(
      state, spec.name,
      [&](walk::WalkSpec& s) { walk::set_param(s.params, spec.name, value, "panel"); },
      param_label(spec, value));
}

void set_param_text(ViewState& state, int index, const std::string& text) {
  state.params.select(index);
  const walk::ParamSpec& spec = state.params.spec();
  change_param(
      state, spec.name,
      [&](walk::WalkSpec& s) { walk::set_param(s.params, spec.name, text, "typed"); },
      std::string(spec.name) + " = " + text + " " + spec.unit);
}

std::string changes_since_start(const ViewState& state) {
  const walk::WalkSpec& now = state.session.spec();
  const walk::WalkSpec& start = state.start;
  std::string changes;
  const auto add = [&](std::string_view what) {
    changes += (changes.empty() ? "" : ", ") + std::string(what);
  };
  if (now.figure != start.figure) add("the figure");
  if (now.gait != start.gait) add("the gait");
  if (now.ik != start.ik) add("the IK mode");
  if (now.fall != start.fall) add("the fall");
  if (now.steps != start.steps) add("the steps");
  for (const walk::ParamSpec& spec : walk::param_specs()) {
    if (!same_written(spec, now.params, start.params)) add(spec.name);
  }
  return changes;
}

void close_topmost(ViewState& state) {
  if (state.params.open) {
    state.params.open = false;
    state.notice = "parameter panel closed (e opens it)";
  } else if (state.help) {
    state.help = false;
    state.notice = "help closed (h opens it)";
  } else {
    state.notice = "Esc closes the panel and the help; q quits";
  }
}

void ask_quit(ViewState& state) {
  const std::string changes = changes_since_start(state);
  if (changes.empty()) {
    state.requests.quit = true;
    return;
  }
  state.quit_asked = true;
  state.notice = "press q again to quit: your changes will be lost (" + changes +
                 "); any other key keeps them";
}

void reset_walk(ViewState& state) {
  const std::string changes = changes_since_start(state);
  if (changes.empty()) {
    state.notice = "0: the walk is already the one it started with";
    return;
  }
  const walk::WalkSpec start = state.start;
  change_walk(
      state, [&](walk::WalkSpec& s) { s = start; },
      "reset to the walk it started with (" + changes + " undone)");
}

void scroll_lesson(ViewState& state, int lines) {
  LessonScroll& scroll = state.lesson_scroll;
  const int span = span_of(state.timeline(), state.player.frame());
  if (scroll.span != span) scroll = {span, 0};
  scroll.offset = std::max(0, scroll.offset + lines);
  if (!state.lesson) state.notice = "no lesson to scroll (open one with --lesson FILE)";
}

void press(ViewState& state, std::string_view key) {
  // After q asked: a second q quits; any other key only keeps the program (a key meant for
  // the walk would otherwise act under a notice that speaks of quitting).
  if (state.quit_asked) {
    state.quit_asked = false;
    if (key == "q") {
      state.requests.quit = true;
    } else {
      state.notice = "still here: quit cancelled";
    }
    return;
  }
  ParamEditor& editor = state.params;
  if (editor.typing) {
    std::string& text = *editor.typing;
    if (is_value_character(key)) {
      text += key;
    } else if (key == "backspace") {
      if (!text.empty()) text.pop_back();
    } else if (key == "enter") {
      const std::string typed = text;
      editor.typing.reset();
      if (!typed.empty()) set_param_text(state, editor.selected, typed);
    } else if (key == "esc") {
      editor.typing.reset();
      state.notice = "typing cancelled";
    } else {
      state.notice = std::string("typing ") + editor.spec().name +
                     ": digits . - e, Backspace; Enter sets it, Esc cancels";
    }
    return;
  }
  if (const Key* bound = find_key(key)) bound->handler(state);
}

}  // namespace preview
