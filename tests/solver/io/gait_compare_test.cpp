// The comparison report's measures (gait_compare.h) on a timeline made by hand, whose
// numbers are known in closed form, and its table on real walks.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "solver/io/gait_compare.h"
#include "solver/model/state_machine.h"
#include "tests/support/hand_made_gait.h"

namespace walk {

TEST_CASE("measure_cycle reads a hand-made gait: 1 s cycles, 60 % stance, 20 % double support") {
  // A natural walk of 100 frames a cycle (dt = 0.01 s): the right foot down for frames
  // [0, 60) of each cycle, the left for [50, 100) and [0, 10): both down 20 % of the time.
  // The hip moves 1.4 m a cycle at a standing height of 1 m; the right knee has two humps
  // (20° at 15 %, 60° at 75 %); the right arm is minus the right thigh.
  Timeline tl = testing::hand_made_gait();
  for (Frame& f : tl.frames) {
    const int i = f.index;
    const double c = std::fmod(i / 100.0, 1.0);
    const double x = 1.4 * i / 100.0;
    at(f.joints, Joint::Hip) = Vec3(x, 1.0 - 0.02 * std::cos(4 * kPi * c), 0);
    f.pose.right.zeta = radians(20 * std::exp(-std::pow((c - 0.15) / 0.05, 2)) +
                                60 * std::exp(-std::pow((c - 0.75) / 0.08, 2)));
    f.pose.right.theta = radians(25 * std::cos(2 * kPi * c));
    f.pose.arm_right.swing = -0.8 * f.pose.right.theta;
  }
  // Right heel strikes at frames 100, 200, 300: the window is [200, 300).
  const CycleMeasures m = measure_cycle(tl);
  CHECK(m.cadence == Approx(120.0));  // two steps a 1 s cycle
  CHECK(m.speed == Approx(1.4));
  CHECK(m.stride_per_leg == Approx(1.4 / (1.0 - 0.02)));  // the hip stands at 0.98 m at frame 0
  CHECK(m.stance == Approx(0.6));
  CHECK(m.double_support == Approx(0.2));
  CHECK(m.knee_humps == 2);
  CHECK(degrees(m.knee_stance_peak) == Approx(20.0).margin(0.01));
  CHECK(degrees(m.knee_swing_peak) == Approx(60.0).margin(0.01));
  CHECK(degrees(m.thigh_max) == Approx(25.0));
  CHECK(degrees(m.thigh_min) == Approx(-25.0).margin(0.01));
  CHECK(m.pelvis == Approx(0.04).margin(1e-4));
  CHECK(m.arm_thigh == Approx(-1.0));
  CHECK(degrees(m.arm_range) == Approx(40.0).margin(0.01));
}

TEST_CASE("the report puts seed, natural and the norms side by side, a verdict a line") {
  WalkSpec spec;
  spec.figure = FigureKind::Stick;
  spec.params = default_params(spec.figure);
  spec.steps = 2;
  const std::string text = compare_gaits(spec);
  CHECK(text.find("natural walk (6 steps") != std::string::npos);
  CHECK(text.find("cadence (steps/min)") != std::string::npos);
  // The seed's 39.5 steps/min is outside 100 … 125, the natural walk's inside.
  CHECK(text.find("natural within; the seed's is not") != std::string::npos);
  CHECK(text.find("natural outside") == std::string::npos);
  // The monster has no natural gait: said, and the seed measured alone.
  spec.figure = FigureKind::Monster;
  spec.params = default_params(spec.figure);
  const std::string monster = compare_gaits(spec);
  CHECK(monster.find("natural walk: none") != std::string::npos);
  CHECK(monster.find("seed outside") != std::string::npos);
}

TEST_CASE("a natural walk whose seed counterpart is refused is reported alone") {
  WalkSpec spec;
  spec.figure = FigureKind::Stick;
  spec.gait = Gait::Natural;
  spec.params = default_params(spec.figure);
  spec.params.dt = 0.005;  // the seed's fall then overshoots its reach: refused
  WalkSpec seed = spec;
  seed.gait = Gait::Seed;
  REQUIRE_THROWS_AS(solve_walk(seed), InputError);
  const std::string text = compare_gaits(spec);
  CHECK(text.find("no comparison with the seed's walk") != std::string::npos);
  CHECK(text.find("out of reach") != std::string::npos);  // the seed's refusal, said
  CHECK(text.find("Gait Profile Score") != std::string::npos);
  // A seed walk's own refusal stays the walk's: thrown, not reported.
  CHECK_THROWS_AS(compare_gaits(seed), InputError);
}

}  // namespace walk
