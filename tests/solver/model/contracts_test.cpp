// Issue 14, "the model never lies": each defect found away from the defaults, as a test
// that failed before its fix. A walk either keeps its contracts or is refused in one line
// (InputError) naming what to change.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/base/input_error.h"
#include "solver/model/state_machine.h"
#include "tests/support/invariants.h"

namespace walk {
namespace {

WalkSpec spec_of(FigureKind figure, int steps, IkMode ik = IkMode::Exact) {
  WalkSpec spec;
  spec.figure = figure;
  spec.params = default_params(figure);
  spec.steps = steps;
  spec.ik = ik;
  return spec;
}

// The refusal's one line, or "" when the walk solves (and then keeps every invariant).
std::string refusal(const WalkSpec& spec) {
  try {
    const Timeline tl = solve_walk(spec);
    testing::check_invariants(tl);
    return "";
  } catch (const InputError& e) {
    const std::string message = e.what();
    REQUIRE(message.find('\n') == std::string::npos);
    return message;
  }
}

double largest_residual(const Timeline& tl) {
  double worst = 0.0;
  for (const Frame& f : tl.frames) worst = std::max(worst, f.ik.residual);
  return worst;
}

}  // namespace

TEST_CASE("exact mode meets its targets at every sv_threshold of the range", "[contracts]") {
  // Was: sv_threshold = 0.01 left a foot 9.7 mm below the ground, 0.05 missed by 0.12·L.
  for (double threshold : {0.0, 1e-8, 0.01, 0.05, 0.1}) {
    WalkSpec spec = spec_of(FigureKind::Stick, 2);
    spec.params.sv_threshold = threshold;
    INFO("sv_threshold " << threshold);
    const Timeline tl = solve_walk(spec);
    testing::check_invariants(tl);
    CHECK(largest_residual(tl) <= 1e-9 * spec.params.L);
  }
}

TEST_CASE("the knee limit holds in the pull-up, or the walk is refused", "[contracts]") {
  // Was: the trailing foot missed its path by 23 cm with `limited: false`.
  WalkSpec clear = spec_of(FigureKind::Monster2, 1);
  clear.params.zeta_max = radians(45);
  clear.params.clearance = 0.3;
  const std::string why = refusal(clear);
  CHECK(why.find("trailing foot") != std::string::npos);
  CHECK(why.find("clearance") != std::string::npos);
  CHECK(why.find("zeta_max") != std::string::npos);
  // Was: 13 exact frames missed by up to 1.6 cm, exit 0. Now refused in one line (the
  // smoothstep-timed foot is out of reach mid-step before the knee limit is met).
  WalkSpec tight = spec_of(FigureKind::Monster, 1);
  tight.params.zeta_max = radians(36);
  tight.params.theta1 = radians(30);
  tight.params.c1 = radians(-60);
  tight.params.s = 1.0;
  CHECK_FALSE(refusal(tight).empty());
  // The lift ends with the knee bent by θ₁ (eq. 2): θ₁ > ζmax cannot be met.
  WalkSpec fold = spec_of(FigureKind::Monster, 1);
  fold.params.zeta_max = radians(30);
  const std::string fold_why = refusal(fold);
  CHECK(fold_why.find("theta1 = 40") != std::string::npos);
  CHECK(fold_why.find("zeta_max") != std::string::npos);
  // Near its open range's end the limit is said by its own digits (it read "0°").
  fold.params.zeta_max = radians(0.00018);
  CHECK(refusal(fold).find("zeta_max = 0.00018°") != std::string::npos);
}

TEST_CASE("no joint and no shape goes below the ground", "[contracts]") {
  // Was: a knee 6.4 cm, a hand 5.4 cm and the body 0.27 m below the floor, exit 0.
  WalkSpec deep = spec_of(FigureKind::Snowman, 2);
  deep.params.c1 = radians(-170);
  deep.params.s = 1.5;
  const std::string why = refusal(deep);
  INFO(why);
  CHECK((why.find("below the ground") != std::string::npos ||
         why.find("lays the body flat") != std::string::npos ||
         why.find("out of reach") != std::string::npos));
  // The ground check itself: a fall to α₁ = 10° puts the body sphere's centre (the hip) at
  // 2L sin 10° = 0.1736 m, its bottom at 0.1736 − w = −0.1264 m, 0.0466 m below the drawn
  // ground at −1.45·0.11·L = −0.07975 m: refused, naming the body and the depth.
  WalkSpec low = spec_of(FigureKind::Monster, 1);
  low.params.theta1 = radians(80);
  low.params.zeta_max = radians(170);
  low.params.c1 = 0.0;
  low.params.c2 = radians(-80 / 0.25);  // α₁ = 90° − 80° at T = N·dt = 0.5 s
  low.params.s = 1.5;
  const std::string low_why = refusal(low);
  INFO(low_why);
  CHECK(low_why.find("below the ground") != std::string::npos);
  CHECK(low_why.find("the body is 0.0466 m") != std::string::npos);
  CHECK(low_why.find("c1 and c2") != std::string::npos);
}

TEST_CASE("arms swing about the vertical and stay within arm_swing at any theta1", "[contracts]") {
  // Was: theta1 = 5° swung an arm to −513° (arm = −(arm_swing/θ₁)·θ, unbounded).
  WalkSpec spec = spec_of(FigureKind::Stick, 1);
  spec.params.theta1 = radians(5);
  spec.params.arm_swing = radians(60);
  spec.params.s = 0.4;
  const Timeline tl = solve_walk(spec);
  testing::check_invariants(tl);
  // At the defaults the arms swing both ways (were −21° … 0°), and the arm opposite the
  // lifted leg moves too (it hung still).
  const Timeline walk = solve_walk(spec_of(FigureKind::Stick, 2));
  double lo = 0, hi = 0, left_in_lift = 0;
  for (const Frame& f : walk.frames) {
    lo = std::min(lo, f.pose.arm_right.swing);
    hi = std::max(hi, f.pose.arm_right.swing);
    if (f.state == StateKind::Lift && f.swing == Side::Right) {
      left_in_lift = std::max(left_in_lift, f.pose.arm_left.swing);
    }
  }
  const double A = walk.spec.params.arm_swing;
  CHECK(lo == Approx(-A).epsilon(1e-12));
  CHECK(hi == Approx(A).epsilon(1e-12));
  CHECK(left_in_lift > 0.5 * A);  // forward, as the right leg lifts
}

TEST_CASE("seed mode reports every jump it makes, and refuses a failed touch-down", "[contracts]") {
  // Was: the dragged foot jumped 5.9 cm into rest while max_drift said 0.012·L.
  const Timeline tl = solve_walk(spec_of(FigureKind::Monster, 1, IkMode::Seed));
  double jump = 0;
  for (size_t i = 1; i < tl.frames.size(); ++i) {
    jump = std::max(jump, testing::joint_move(tl.frames[i - 1], tl.frames[i]));
  }
  const StateSpan& rest = tl.spans.back();
  const double into_rest =
      testing::joint_move(tl.frames[static_cast<size_t>(rest.first - 1)], tl.frames.back());
  CHECK(into_rest > 0.01);  // the open loop does end off the rest pose
  CHECK(tl.max_drift * tl.spec.params.L >= into_rest * (1 - 1e-12));
  // Coarse N: with s = 0.32 m just past the fallen hip (x = 2L cos 72° = 0.309 m) and
  // θ₁ = 60°, the open-loop foot lands short, behind the hip; refused, naming N. (It walked
  // the figure backward.) The same walk at N = 25 lands ahead and solves.
  for (int N : {2, 3}) {
    WalkSpec coarse = spec_of(FigureKind::Monster, 1, IkMode::Seed);
    coarse.params.N = N;
    coarse.params.dt = 0.5 / N;  // the same fall to α₁ = 72°
    coarse.params.s = 0.32;
    coarse.params.theta1 = radians(60);
    const std::string why = refusal(coarse);
    INFO(why);
    CHECK(why.find("touch-down with N = " + std::to_string(N)) != std::string::npos);
    CHECK(why.find("behind the hip") != std::string::npos);
    coarse.params.N = 25;
    coarse.params.dt = 0.02;
    CHECK(refusal(coarse).empty());
  }
}

TEST_CASE("every figure's seams are as smooth as its states, at the defaults", "[contracts]") {
  // Was: every seam repeated a frame; the first lift frame bent the knee 11° (17× the lift's
  // mean), the last pull-up frame straightened the support knee ~7°.
  for (FigureKind figure :
       {FigureKind::Monster, FigureKind::Monster2, FigureKind::Snowman, FigureKind::Stick}) {
    for (IkMode ik : {IkMode::Exact, IkMode::Seed}) {
      INFO(figure_name(figure) << " " << ik_mode_name(ik));
      const Timeline tl = solve_walk(spec_of(figure, 3, ik));
      testing::check_invariants(tl);
      CHECK(testing::worst_seam_ratio(tl) <= 2.0);
      // The lift's first frame bends the knee by at most twice what the lift's frames inside
      // do (it was 17× their mean). (With smoothstep it is about their largest: near the
      // straight knee ζ ∝ √v(t) = t·√(3 − 2t), whose slope is largest at t = 0.)
      const StateSpan& lift = tl.spans[1];
      REQUIRE(lift.state == StateKind::Lift);
      auto zeta = [&](int k) { return tl.frames[static_cast<size_t>(k)].pose.right.zeta; };
      double inside = 0;
      for (int k = lift.first + 1; k < lift.last; ++k) {
        inside = std::max(inside, zeta(k) - zeta(k - 1));
      }
      CHECK(zeta(lift.first) > 0.0);
      CHECK(zeta(lift.first) <= 2 * inside);
    }
  }
}

TEST_CASE("a walk over the frame cap is refused before it is allocated", "[contracts]") {
  WalkSpec huge = spec_of(FigureKind::Monster, 1000);
  huge.params.N = 10000;
  huge.params.dt = 0.00005;
  const std::string why = refusal(huge);
  CHECK(why.find(std::to_string(kMaxFrames)) != std::string::npos);
  // The phase-1 dragged stick: a tiny dtheta4 makes the pull-up long; counted too.
  WalkSpec slow = spec_of(FigureKind::Monster, 1);
  slow.params.dtheta4 = radians(1e-6);
  CHECK(refusal(slow).find("dtheta4") != std::string::npos);
}

TEST_CASE("at N = 1 no foot is planted while it moves", "[contracts]") {
  // Was: the trailing foot was flagged planted while it moved a whole step in one frame.
  for (FigureKind figure : {FigureKind::Monster2, FigureKind::Stick}) {
    WalkSpec spec = spec_of(figure, 2);
    spec.params.N = 1;
    spec.params.dt = 0.5;
    INFO(figure_name(figure) << ": " << refusal(spec));
    CHECK(refusal(spec).empty());  // solves, and check_invariants' no-slide rule holds
  }
}

}  // namespace walk
