// --format json: the text parses as JSON, and every value in it is the timeline's own, to
// the 12 significant digits the CSV writes (checked against the Frame fields directly, not
// against the writer's output).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "solver/io/export.h"
#include "solver/io/number_text.h"
#include "solver/model/state_machine.h"

namespace walk {
namespace {

using nlohmann::json;

// Equal to 12 significant digits: what %.12g of `expected` reads back as.
bool same_number(const json& written, double expected) {
  return written.is_number() && written.get<double>() == rounded_to_full_number(expected);
}

TEST_CASE("the JSON timeline holds every frame's values to 12 significant digits") {
  for (const FigureKind figure : {FigureKind::Stick, FigureKind::Monster}) {
    WalkSpec spec;
    spec.figure = figure;
    spec.params = default_params(figure);
    spec.steps = 2;
    const Timeline timeline = solve_walk(spec);
    const json doc = json::parse(to_json(timeline));
    CHECK(doc["figure"] == std::string(figure_name(figure)));
    CHECK(doc["steps"] == 2);
    CHECK(same_number(doc["max_drift"], timeline.max_drift));
    for (const ParamSpec& p : param_specs()) {
      CHECK(same_number(doc["params"][std::string(p.name)], written_value(p, spec.params)));
    }
    REQUIRE(doc["spans"].size() == timeline.spans.size());
    for (size_t i = 0; i < timeline.spans.size(); ++i) {
      const StateSpan& s = timeline.spans[i];
      const json& w = doc["spans"][i];
      CHECK(w["state"] == state_name(s.state));
      CHECK(w["first"] == s.first);
      CHECK(w["last"] == s.last);
      CHECK(same_number(w["drift"], s.drift));
    }
    REQUIRE(doc["frames"].size() == timeline.frames.size());
    for (size_t i = 0; i < timeline.frames.size(); ++i) {
      const Frame& f = timeline.frames[i];
      const json& w = doc["frames"][i];
      CHECK(w["frame"] == f.index);
      CHECK(w["leg"] == side_letter(f.swing));
      CHECK(same_number(w["time"], f.time));
      CHECK(same_number(w["alpha_deg"], degrees(f.alpha)));
      CHECK(same_number(w["zeta_l_deg"], degrees(f.pose.left.zeta)));
      CHECK(w["planted_r"] == f.planted_right);
      for (int k = 0; k < kJointCount; ++k) {
        const Vec3& p = f.joints[static_cast<size_t>(k)];
        const json& v = w["joints"][std::string(joint_name(static_cast<Joint>(k)))];
        REQUIRE(v.size() == 3);
        for (int c = 0; c < 3; ++c) CHECK(same_number(v[static_cast<size_t>(c)], p[c]));
      }
      const json& ik = w["ik"];
      CHECK(ik["equation"] == f.equation);
      for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 2; ++c) {
          CHECK(same_number(ik["J"][static_cast<size_t>(r)][static_cast<size_t>(c)], f.ik.J(r, c)));
        }
      }
      CHECK(same_number(ik["condition"], f.ik.condition));
      CHECK(same_number(ik["residual"], f.ik.residual));
      CHECK(ik["iterations"] == f.ik.iterations);
    }
  }
}

TEST_CASE("the JSON timeline is one parameter, span and frame a line") {
  WalkSpec spec;
  spec.figure = FigureKind::Stick;
  spec.params = default_params(spec.figure);
  spec.steps = 1;
  const Timeline timeline = solve_walk(spec);
  const std::string text = to_json(timeline);
  const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  // { + 6 scalars + params (open, one each, close) + spans (open, each, close) + frames
  // (open, three lines each, close) + }.
  CHECK(lines == 1 + 6 + param_specs().size() + 2 + timeline.spans.size() + 2 +
                     3 * timeline.frames.size() + 2 + 1);
  CHECK(text.back() == '\n');
}

}  // namespace
}  // namespace walk
