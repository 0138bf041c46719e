// The natural gait (issue 12): its clock against the closed forms of natural_timing.h, its
// walk against the goals for an adult — each measured here from the frames, as a
// gait lab would (heel strikes and toe-offs from the feet's contacts, the hip's advance, the
// joint angles), not taken from the model's own numbers — and its refusals.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "solver/base/correlation.h"
#include "solver/base/input_error.h"
#include "solver/model/natural_gait.h"
#include "solver/model/natural_timing.h"
#include "solver/model/state_machine.h"
#include "tests/support/invariants.h"

namespace walk {
namespace {

WalkSpec natural(FigureKind figure, int steps) {
  WalkSpec spec;
  spec.figure = figure;
  spec.params = default_params(figure);
  spec.steps = steps;
  spec.gait = Gait::Natural;
  return spec;
}

Contact contact(const Frame& f, Side side) {
  return side == Side::Right ? f.contact_right : f.contact_left;
}

// Frames where `side`'s foot meets the ground after a swing (heel strike), and its last
// frame on the ground before one (toe-off).
std::vector<int> heel_strikes(const Timeline& tl, Side side) {
  std::vector<int> out;
  for (size_t i = 1; i < tl.frames.size(); ++i) {
    if (contact(tl.frames[i - 1], side) == Contact::Swing &&
        contact(tl.frames[i], side) != Contact::Swing) {
      out.push_back(static_cast<int>(i));
    }
  }
  return out;
}

// Local maxima of a cyclic curve that stand out by at least `prominence` from the lowest
// point on either side before a higher one: the "humps" a gait lab counts.
int humps(const std::vector<double>& curve, double prominence) {
  const int n = static_cast<int>(curve.size());
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const double v = curve[static_cast<size_t>(i)];
    auto at = [&](int k) { return curve[static_cast<size_t>(((k % n) + n) % n)]; };
    if (!(v > at(i - 1) && v >= at(i + 1))) continue;
    double left = v, right = v;
    for (int k = 1; k < n && at(i - k) <= v; ++k) left = std::min(left, at(i - k));
    for (int k = 1; k < n && at(i + k) <= v; ++k) right = std::min(right, at(i + k));
    if (v - std::max(left, right) >= prominence) ++count;
  }
  return count;
}

}  // namespace

TEST_CASE("the natural clock is Alexander's dynamic similarity (eqs. N1-N2)") {
  Params p = default_params(FigureKind::Stick);
  const double l = standing_hip_height(p);
  // l = ankle_height + 2L cos(2.5°): 0.039/0.245·0.43 + 0.86·cos(2.5°).
  CHECK(l == Approx(0.039 / 0.245 * 0.43 + 0.86 * std::cos(radians(2.5))).epsilon(1e-12));
  const NaturalTiming t = natural_timing(p, l);
  CHECK(t.speed == Approx(std::sqrt(0.18 * 9.81 * l)).epsilon(1e-12));
  CHECK(t.stride == Approx(2.3 * l * std::pow(0.18, 0.3)).epsilon(1e-12));
  CHECK(t.step_time == Approx(t.stride / 2 / t.speed).epsilon(1e-12));
  // A speed picks the Froude number instead: 1.3 m/s over l.
  p.speed = 1.3;
  CHECK(natural_timing(p, l).froude == Approx(1.3 * 1.3 / (9.81 * l)).epsilon(1e-12));
  // Outside froude's range [0.05, 0.5]: refused, naming the speeds that would do.
  p.speed = 3.0;
  CHECK_THROWS_WITH(natural_timing(p, l), Catch::Contains("allowed froude [0.05, 0.5]") &&
                                              Catch::Contains("so speed in [0.675, 2.13] m/s"));
}

TEST_CASE("the hip's clock: a steady step takes T = S/v, the walk starts and stops at rest") {
  const WalkSpec spec = natural(FigureKind::Stick, 8);
  const Timeline tl = solve_walk(spec);
  testing::check_invariants(tl);
  const NaturalTiming t = natural_timing(spec.params, standing_hip_height(spec.params));
  const auto strikes = heel_strikes(tl, Side::Right);
  REQUIRE(strikes.size() >= 3);
  // Between two right heel strikes in the steady part: one stride, in 2T (to a frame).
  const Frame& a = tl.frames[static_cast<size_t>(strikes[1])];
  const Frame& b = tl.frames[static_cast<size_t>(strikes[2])];
  const double dt = spec.params.dt;
  CHECK(std::abs((b.time - a.time) - 2 * t.step_time) <= dt);
  CHECK(at(b.joints, Joint::Hip).x() - at(a.joints, Joint::Hip).x() ==
        Approx(t.stride).margin(2 * t.speed * dt));
  // The walk covers (K − 1)·S: a first step of S from the feet together, K − 2 steady steps,
  // and a closing step that sets the last foot beside the other.
  CHECK(at(tl.frames.back().joints, Joint::Hip).x() == Approx(7 * t.step).epsilon(1e-12));
  // Starting and stopping take time: the first and last moves are the smallest.
  const auto move = [&](size_t i) {
    return at(tl.frames[i].joints, Joint::Hip).x() - at(tl.frames[i - 1].joints, Joint::Hip).x();
  };
  CHECK(move(1) < 0.2 * t.speed * dt);
  CHECK(move(tl.frames.size() - 1) < 0.2 * t.speed * dt);
}

TEST_CASE("the stick person's natural walk is an adult's (issue 12's goals, measured)") {
  const WalkSpec spec = natural(FigureKind::Stick, 6);
  const Timeline tl = solve_walk(spec);
  testing::check_invariants(tl);
  const Params& p = spec.params;
  const auto strikes = heel_strikes(tl, Side::Right);
  REQUIRE(strikes.size() >= 3);
  // One steady gait cycle: right heel strike to right heel strike, after the first step.
  const size_t c0 = static_cast<size_t>(strikes[1]), c1 = static_cast<size_t>(strikes[2]);
  const double cycle = tl.frames[c1].time - tl.frames[c0].time;
  const double advance =
      at(tl.frames[c1].joints, Joint::Hip).x() - at(tl.frames[c0].joints, Joint::Hip).x();
  const double leg = at(tl.frames.front().joints, Joint::Hip).y();  // standing hip height
  const double speed = advance / cycle;
  CHECK(120.0 / cycle >= 100);  // cadence, steps a minute
  CHECK(120.0 / cycle <= 125);
  CHECK(speed >= 1.1);
  CHECK(speed <= 1.5);
  CHECK(advance / leg >= 1.3);
  CHECK(advance / leg <= 1.7);
  CHECK(speed * speed / (p.gravity * leg) >= 0.15);
  CHECK(speed * speed / (p.gravity * leg) <= 0.35);

  int stance = 0, both = 0;
  std::vector<double> knee, thigh, arm, hip_y;
  for (size_t i = c0; i < c1; ++i) {
    const Frame& f = tl.frames[i];
    stance += f.contact_right != Contact::Swing;
    both += f.contact_right != Contact::Swing && f.contact_left != Contact::Swing;
    knee.push_back(degrees(f.pose.right.zeta));
    thigh.push_back(degrees(f.pose.right.theta - f.pose.pitch));
    arm.push_back(degrees(f.pose.arm_right.swing));
    hip_y.push_back(at(f.joints, Joint::Hip).y());
    CHECK(std::abs(degrees(f.pose.pitch)) <= 5);
  }
  const double n = static_cast<double>(c1 - c0);
  CHECK(stance / n >= 0.57);
  CHECK(stance / n <= 0.63);
  CHECK(both / n >= 0.15);
  CHECK(both / n <= 0.25);
  // The knee: two humps a cycle, a stance flexion of 10–25° in the first 30 % and a swing
  // peak of 55–70°.
  CHECK(humps(knee, 3.0) == 2);
  const double stance_peak = *std::max_element(knee.begin(), knee.begin() + knee.size() * 3 / 10);
  CHECK(stance_peak >= 10);
  CHECK(stance_peak <= 25);
  const double swing_peak = *std::max_element(knee.begin(), knee.end());
  CHECK(swing_peak >= 55);
  CHECK(swing_peak <= 70);
  const auto [thigh_lo, thigh_hi] = std::minmax_element(thigh.begin(), thigh.end());
  CHECK(*thigh_hi >= 20);
  CHECK(*thigh_hi <= 35);
  CHECK(*thigh_lo <= -5);
  CHECK(*thigh_lo >= -20);
  const auto [y_lo, y_hi] = std::minmax_element(hip_y.begin(), hip_y.end());
  CHECK(*y_hi - *y_lo >= 0.025);
  CHECK(*y_hi - *y_lo <= 0.055);
  const auto [arm_lo, arm_hi] = std::minmax_element(arm.begin(), arm.end());
  CHECK(*arm_hi - *arm_lo >= 20);
  CHECK(*arm_hi - *arm_lo <= 50);
  CHECK(correlation(arm, thigh) < -0.8);
}

TEST_CASE("every natural figure keeps the invariants at its defaults, K = 2 to 9") {
  for (FigureKind figure : {FigureKind::Monster2, FigureKind::Snowman, FigureKind::Stick}) {
    for (int steps = 2; steps <= 9; ++steps) {
      INFO(figure_name(figure) << " steps " << steps);
      const Timeline tl = solve_walk(natural(figure, steps));
      testing::check_invariants(tl);
      // Each step has its double support; K − 1 heel strikes and one flat closing step.
      const size_t strikes =
          heel_strikes(tl, Side::Right).size() + heel_strikes(tl, Side::Left).size();
      CHECK(strikes == static_cast<size_t>(steps));
      for (int k = 0; k < steps; ++k) {
        CHECK_NOTHROW(tl.at_state(StateKind::Double, 0.5, k));
        CHECK_NOTHROW(tl.at_state(StateKind::Single, 0.5, k));
      }
    }
  }
}

TEST_CASE("the natural gait refuses what it cannot walk, in one line") {
  WalkSpec spec = natural(FigureKind::Monster, 4);
  CHECK_THROWS_WITH(solve_walk(spec), Catch::Contains("needs a knee in each leg"));
  spec = natural(FigureKind::Stick, 1);
  CHECK_THROWS_WITH(solve_walk(spec), Catch::Contains("allowed [2, 1000]"));
  spec = natural(FigureKind::Stick, 4);
  spec.ik = IkMode::Seed;
  CHECK_THROWS_WITH(solve_walk(spec), Catch::Contains("use --ik exact"));
  spec = natural(FigureKind::Stick, 4);
  spec.params.zeta_max = radians(50);
  CHECK_THROWS_WITH(solve_walk(spec), Catch::Contains("zeta_max = 50°"));
  spec = natural(FigureKind::Stick, 4);
  spec.params.foot_length = 0.5;
  CHECK_THROWS_WITH(solve_walk(spec), Catch::Contains("foot_length = 0.5 m is out of range"));
  spec = natural(FigureKind::Stick, 1000);
  spec.params.dt = 1e-4;
  CHECK_THROWS_WITH(solve_walk(spec), Catch::Contains("more than the 250000"));
}

}  // namespace walk
