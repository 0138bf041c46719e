// --format json: the text parses as JSON, and every value in it is the timeline's own, to
// the 12 significant digits the CSV writes (checked against the Frame fields directly, not
// against the writer's output).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "solver/base/number_text.h"
#include "solver/io/export.h"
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
      CHECK(same_number(w["seam"], s.seam));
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

TEST_CASE("every JSON span has its seam, the largest joint jump into it, beside its drift") {
  // Three frames by hand: a pose, the same pose again (a state that begins where the last
  // one ended: seam 0), then the right knee jumps by (0.3, 0.4, 0) and the right foot by
  // (0, 0.1, 0): the largest jump is |(0.3, 0.4, 0)| = 0.5 m.
  Timeline timeline;
  Frame frame;
  frame.joints.fill(Vec3(0.0, 1.0, 0.0));
  for (int i = 0; i < 3; ++i) {
    frame.index = i;
    if (i == 2) {
      frame.joints[static_cast<size_t>(Joint::KneeR)] += Vec3(0.3, 0.4, 0.0);
      frame.joints[static_cast<size_t>(Joint::FootR)] += Vec3(0.0, 0.1, 0.0);
    }
    timeline.frames.push_back(frame);
  }
  // What close_span (solver/model/state.cpp) records for these frames; the drift differs
  // from the seam so that one written in the other's place shows.
  timeline.spans = {{0, Side::Right, StateKind::Rest, 0, 0, 0.0, 0.0},
                    {0, Side::Right, StateKind::Lift, 1, 1, 0.0, 0.0},
                    {0, Side::Right, StateKind::Step, 2, 2, 0.25, 0.5}};
  const nlohmann::ordered_json doc = nlohmann::ordered_json::parse(to_json(timeline));
  const auto& spans = doc["spans"];
  REQUIRE(spans.size() == 3);
  for (const auto& span : spans) {
    REQUIRE(span.contains("seam"));
    // Beside the drift: the key right after it.
    auto drift = span.find("drift");
    REQUIRE(drift != span.end());
    CHECK((++drift).key() == "seam");
  }
  CHECK(spans[0]["seam"] == 0.0);
  CHECK(spans[1]["seam"] == 0.0);
  CHECK(spans[2]["seam"] == 0.5);
  CHECK(spans[2]["drift"] == 0.25);
}

TEST_CASE("the JSON timeline is one parameter, span and frame a line") {
  WalkSpec spec;
  spec.figure = FigureKind::Stick;
  spec.params = default_params(spec.figure);
  spec.steps = 1;
  const Timeline timeline = solve_walk(spec);
  const std::string text = to_json(timeline);
  const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
  // { + 7 scalars + params (open, one each, close) + spans (open, each, close) + frames
  // (open, three lines each, close) + }.
  CHECK(lines == 1 + 7 + param_specs().size() + 2 + timeline.spans.size() + 2 +
                     3 * timeline.frames.size() + 2 + 1);
  CHECK(text.back() == '\n');
  // Written a frame at a time, it is the document timeline_json holds, value for value.
  CHECK(nlohmann::ordered_json::parse(text) == timeline_json(timeline));
}

}  // namespace
}  // namespace walk
