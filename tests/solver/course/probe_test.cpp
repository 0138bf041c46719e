// The probes of the natural gait: its clock (natural.*), its phases (double, single), its
// feet (contact, foot pitch, heel and toe) and its events (heel_strike, toe_off, hip_past).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "solver/base/input_error.h"
#include "solver/course/probe.h"
#include "solver/model/state_machine.h"

namespace {

using Catch::Contains;

// The stick person's natural walk, K steps, solved once per spec the test asks for.
walk::WalkSpec natural_walk(int steps = 4) {
  walk::WalkSpec spec;
  spec.figure = walk::FigureKind::Stick;
  spec.params = walk::default_params(spec.figure);
  spec.gait = walk::Gait::Natural;
  spec.steps = steps;
  return spec;
}

double probe(const std::string& text, const walk::WalkSpec& spec) {
  walk::Timeline solved;
  const walk::SolveWalk solve = [&solved](const walk::WalkSpec& s) -> const walk::Timeline& {
    solved = walk::solve_walk(s);
    return solved;
  };
  return walk::evaluate_probe(walk::parse_probe(text), spec, solve);
}

constexpr double kPi = 3.14159265358979323846;

}  // namespace

TEST_CASE("natural.* is the natural gait's clock from the leg and gravity (eqs. N1-N2)",
          "[probe]") {
  walk::WalkSpec spec = natural_walk();
  // A leg of round numbers: l = 0.1 + 2 · 0.5 · cos 2.5°.
  REQUIRE_NOTHROW(walk::set_param(spec.params, "L", 0.5, "test"));
  REQUIRE_NOTHROW(walk::set_param(spec.params, "ankle_height", 0.1, "test"));
  REQUIRE_NOTHROW(walk::set_param(spec.params, "froude", 0.25, "test"));
  const double l = 0.1 + std::cos(2.5 * kPi / 180);
  const double v = std::sqrt(0.25 * 9.81 * l);
  const double stride = 2.3 * l * std::pow(0.25, 0.3);
  CHECK(probe("natural.leg", spec) == Approx(l).epsilon(1e-12));
  CHECK(probe("natural.speed", spec) == Approx(v).epsilon(1e-12));
  CHECK(probe("natural.froude", spec) == Approx(0.25).epsilon(1e-12));
  CHECK(probe("natural.stride", spec) == Approx(stride).epsilon(1e-12));
  CHECK(probe("natural.step", spec) == Approx(stride / 2).epsilon(1e-12));
  CHECK(probe("natural.step_time", spec) == Approx(stride / 2 / v).epsilon(1e-12));
  CHECK(probe("natural.cadence", spec) == Approx(60 * v / (stride / 2)).epsilon(1e-12));
  CHECK(probe("natural.duty", spec) == Approx(0.6).epsilon(1e-12));
  // A given speed picks the Froude number instead.
  CHECK(probe("with(speed=1.2).natural.froude", spec) == Approx(1.44 / (9.81 * l)).epsilon(1e-12));
  CHECK_THROWS_WITH(probe("natural.sped", spec), Contains("did you mean 'speed'?"));
  CHECK_THROWS_WITH(probe("natural(x=1).speed", spec), Contains("'x' is not an argument"));
}

TEST_CASE("heel_strike(k) and toe_off(k) find the frames where a foot lands and leaves",
          "[probe]") {
  const walk::WalkSpec spec = natural_walk(4);
  // A K-step walk has K swings, so K toe-offs, and K − 1 heel strikes (the closing foot is set
  // down flat beside the other).
  for (int k = 0; k < 3; ++k) {
    INFO("heel strike " << k);
    const std::string at = "walk.heel_strike(" + std::to_string(k) + ")";
    const std::string foot = k % 2 == 0 ? "r" : "l";   // swings alternate from the right
    CHECK(probe(at + ".contact_" + foot, spec) == 1);  // on its heel …
    const double index = probe(at + ".index", spec);
    CHECK(probe("walk.frame(" + std::to_string(static_cast<int>(index) - 1) + ").contact_" + foot,
                spec) == 0);  // … after a swing
    // It lands with the hip past (k + ½)·S, the heel a fifth of the foot behind (k + 1)·S.
    const double S = probe("natural.step", spec);
    CHECK(probe(at + ".hip.x", spec) >= (k + 0.5) * S);
    const double heel = 0.2 * spec.params.foot_length;
    CHECK(probe(at + ".heel_" + foot + ".x", spec) == Approx((k + 1) * S - heel).margin(1e-9));
    CHECK(probe(at + ".heel_" + foot + ".y", spec) == Approx(0).margin(1e-9));
    CHECK(probe(at + ".foot_pitch_" + foot + "_deg", spec) > 14);  // toe up 15° at landing
  }
  CHECK_THROWS_WITH(
      probe("walk.heel_strike(3).index", spec),
      Contains("heel_strike(3) is out of range; the walk has 3 heel strikes, 0 to 2"));
  for (int k = 0; k < 4; ++k) {
    const std::string at = "walk.toe_off(" + std::to_string(k) + ")";
    const std::string foot = k % 2 == 0 ? "r" : "l";
    CHECK(probe(at + ".contact_" + foot, spec) == 0);
    CHECK(probe(at + ".planted_" + foot, spec) == 0);
  }
  CHECK_THROWS_WITH(probe("walk.toe_off(4).index", spec), Contains("the walk has 4 toe-offs"));
  CHECK_THROWS_WITH(probe("single.heel_strike(0).index", spec), Contains("is the walk's"));
  CHECK_THROWS_WITH(probe("walk.toe_of(0).index", spec), Contains("did you mean 'toe_off'?"));
}

TEST_CASE("hip_past(x) is the first frame whose hip is at or past x", "[probe]") {
  const walk::WalkSpec spec = natural_walk(4);
  const double index = probe("walk.hip_past(0.5).index", spec);
  REQUIRE(index > 0);
  CHECK(probe("walk.hip_past(0.5).hip.x", spec) >= 0.5);
  CHECK(probe("walk.frame(" + std::to_string(static_cast<int>(index) - 1) + ").hip.x", spec) < 0.5);
  CHECK(probe("walk.hip_past(0).index", spec) == 0);
  CHECK_THROWS_WITH(probe("walk.hip_past(100).index", spec), Contains("never reaches x = 100"));
}

TEST_CASE("the natural gait's phases are probe heads: double and single support", "[probe]") {
  const walk::WalkSpec spec = natural_walk(4);
  // Step 1 starts at heel strike 0: both feet down, then the left foot swings.
  CHECK(probe("double[1].first", spec) == probe("walk.heel_strike(0).index", spec));
  CHECK(probe("single[1].first", spec) == probe("walk.toe_off(1).index", spec));
  CHECK(probe("double[1].min.planted_l", spec) == 1);
  // (min and max also read the state's i = 0 frame, the last of the double support.)
  CHECK(probe("single[1].frame(1).planted_l", spec) == 0);
  CHECK(probe("single[1].end.planted_l", spec) == 0);
  // In single support the stance foot is flat (2) or on its toe (3), never on its heel.
  CHECK(probe("single[1].frame(1).contact_r", spec) >= 2);
  CHECK(probe("single[1].end.contact_r", spec) >= 2);
  CHECK_THROWS_WITH(probe("lift.start.hip.x", spec), Contains("has no state 'lift'"));
}

TEST_CASE("with(gait=...) switches a probe term between the seed's walk and a person's",
          "[probe]") {
  walk::WalkSpec spec = natural_walk(2);
  // The seed's two steps: 1 + 2 · (3 · 25 + 1) = 153 frames, the last at 152 · 0.02 s.
  CHECK(probe("with(gait=seed).walk.end.time", spec) == Approx(3.04).margin(1e-12));
  spec.gait = walk::Gait::Seed;
  CHECK(probe("with(gait=natural).walk.end.hip.x", spec) ==
        Approx(probe("natural.step", spec)).margin(1e-9));  // (K − 1)·S
  CHECK_THROWS_WITH(probe("with(gait=natral).walk.end.time", spec),
                    Contains("did you mean 'natural'?"));
}
