// The IK of eqs. (5)–(6): the straight-knee singularity (erratum), the knee-back branch,
// exact mode against an independent analytic oracle, and the seed mode's drift.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "solver/model/ik.h"
#include "solver/model/state2_lift.h"
#include "solver/model/state3_step.h"
#include "solver/model/state4_pullup.h"
#include "solver/model/state_machine.h"

using namespace walk;

namespace {

// The oracle, written here from scratch and not with the solver's helpers: a two-link leg
// of equal links L from the hip H to the foot P (angles from straight down, forward +).
// The knee's interior angle γ obeys the law of cosines r² = 2L² − 2L² cos γ, and ζ = π − γ;
// the thigh leads the hip→foot line by ζ/2 (the triangle is isosceles).
Vec2 oracle_leg(double L, const Vec2& hip, double pitch, const Vec2& foot) {
  const Vec2 d = foot - hip;
  const double r = d.norm();
  const double gamma = std::acos((2 * L * L - r * r) / (2 * L * L));
  const double zeta = kPi - gamma;
  const double line = std::atan2(d.x(), -d.y());  // hip→foot from straight down
  return {line + zeta / 2 + pitch, zeta};
}

}  // namespace

TEST_CASE("erratum: at rest a plain pseudo-inverse step bends the knee forward") {
  // At θ = ζ = 0, eq. (4) gives J = [[2L, −L], [0, 0]] (rank 1). Its pseudo-inverse is
  // Jᵀ/(5L²) (J Jᵀ = diag(5L², 0)), so δ = J⁺(δx, δy) = (2δx, −δx)/(5L): ζ goes negative.
  const double L = 0.5;
  const Vec2 dp = (lift_end(L, radians(40)) - lift_start()) / 25;
  const Mat2 J = lift_jacobian(L, Vec2::Zero());
  CHECK(J(0, 0) == Approx(2 * L));
  CHECK(J(0, 1) == Approx(-L));
  CHECK(std::abs(J(1, 0)) < 1e-15);
  CHECK(std::abs(J(1, 1)) < 1e-15);
  const Vec2 plain = pseudo_inverse(svd2(J), 1e-8) * dp;
  CHECK(plain[0] == Approx(2 * dp.x() / (5 * L)));
  CHECK(plain[1] == Approx(-dp.x() / (5 * L)));
  CHECK(plain[1] < 0);  // the knee would bend forward

  // The solver's step takes the knee-back branch instead: ζ > 0 and the foot where asked.
  IkSettings settings;
  settings.L = L;
  IkReport report;
  const Vec2 q = ik_step(LiftChain{L}, Vec2::Zero(), dp, settings, &report);
  CHECK(report.branch);
  CHECK(q[1] > 0);
  CHECK((lift_foot(L, q) - dp).norm() < 1e-12);
}

TEST_CASE("the knee-back branch equals the law-of-cosines oracle for all three chains") {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0, 1);
  const double L = 0.5;
  for (int n = 0; n < 1000; ++n) {
    // A target inside the annulus, at a random direction below the hip.
    const double r = 2 * L * (0.2 + 0.79 * u(rng));
    const double psi = -1.2 + 2.4 * u(rng);
    const Vec2 hip{0, 2 * L};
    const Vec2 foot = hip + r * Vec2(std::sin(psi), -std::cos(psi));
    const Vec2 q = knee_back_ik(LiftChain{L}, L, L, foot);
    REQUIRE((q - oracle_leg(L, hip, 0, foot)).norm() < 1e-9);
    REQUIRE((lift_foot(L, q) - foot).norm() < 1e-12);
    // State 3 at some α: the same oracle with the hip on the fall circle and pitch 90° − α.
    const double alpha = radians(60 + 30 * u(rng));
    const Vec2 step_target = step_hip(L, alpha) + r * Vec2(std::sin(psi), -std::cos(psi));
    const Vec2 qs = knee_back_ik(StepChain{L, alpha}, L, L, step_target);
    REQUIRE((qs - oracle_leg(L, step_hip(L, alpha), kPi / 2 - alpha, step_target)).norm() < 1e-9);
    // State 4: eq. (13) puts the hip where asked with ζ ≥ 0.
    const Vec2 hip_target = Vec2(0.5, 0) + r * Vec2(-std::sin(psi), std::cos(psi));
    const Vec2 qp = knee_back_ik(PullupChain{L, 0.5}, L, L, hip_target);
    REQUIRE(qp[1] >= 0);
    REQUIRE((pullup_hip(L, 0.5, qp) - hip_target).norm() < 1e-12);
  }
}

TEST_CASE("exact mode agrees with the analytic oracle at every frame to 1e-9 L") {
  for (FallModel fall : {FallModel::Quadratic, FallModel::Pendulum}) {
    WalkSpec spec;
    spec.steps = 2;
    spec.fall = fall;
    const Timeline tl = solve_walk(spec);
    const Params& p = spec.params;
    int checked = 0;
    for (const Frame& f : tl.frames) {
      if (f.state != StateKind::Lift && f.state != StateKind::Step) continue;
      // The swing (right) leg: the oracle from the frame's hip, pitch and IK target.
      const Vec2 hip = f.pose.hip;
      const Vec2 q = oracle_leg(p.L, hip, f.pose.pitch, f.ik.target);
      INFO("frame " << f.index);
      REQUIRE(std::abs(q[0] - f.pose.right.theta) * p.L < 1e-9 * p.L + 1e-9);
      REQUIRE(std::abs(q[1] - f.pose.right.zeta) * p.L < 1e-9 * p.L + 1e-9);
      REQUIRE(f.ik.residual <= 1e-12 * p.L);
      ++checked;
    }
    REQUIRE(checked == 2 * spec.steps * p.N);  // each lift and step has frames i = 1 … N
  }
}

TEST_CASE("seed mode's drift shrinks roughly as 1/N") {
  // Open loop, each step's linearisation error is O(1/N²); N of them add up to O(1/N).
  // So quadrupling N should divide the state-end drift by about 4 (we accept 2.5 to 6).
  for (FallModel fall : {FallModel::Quadratic, FallModel::Pendulum}) {
    auto drift = [fall](int N) {
      WalkSpec spec;
      spec.ik = IkMode::Seed;
      spec.fall = fall;
      spec.steps = 1;
      spec.params.N = N;
      spec.params.dt = 0.5 / N;  // the same fall in time, α₁ unchanged
      const Timeline tl = solve_walk(spec);
      double lift = 0, states = 0, rest = 0;
      for (const StateSpan& s : tl.spans) {
        if (s.state == StateKind::Lift) lift = s.drift;
        if (s.state == StateKind::Rest) rest = std::max(rest, s.drift);
        if (s.state != StateKind::Rest) states = std::max(states, s.drift);
      }
      REQUIRE(tl.max_drift == std::max(states, rest));
      return std::array{lift, states, rest};
    };
    const auto d20 = drift(20);
    const auto d80 = drift(80);
    INFO("lift drift " << d20[0] << " -> " << d80[0] << ", states " << d20[1] << " -> " << d80[1]
                       << ", jump into rest " << d20[2] << " -> " << d80[2]);
    CHECK(d20[0] > 1e-4);  // the drift is real, not hidden
    CHECK(d20[0] / d80[0] == Approx(4.0).margin(1.5));
    CHECK(d20[1] / d80[1] == Approx(4.0).margin(2.0));
    // The jump into rest: the hip left δ ∝ 1/N too low holds the phase-1 stick at
    // θ ≈ √(δ/L), so its foot jumps by ∝ √δ: quadrupling N halves it.
    CHECK(d20[2] / d80[2] == Approx(2.0).margin(0.6));
  }
}

TEST_CASE("exact mode meets every state's end target to 1e-9 L") {
  WalkSpec spec;
  spec.steps = 3;
  const Timeline tl = solve_walk(spec);
  for (const StateSpan& s : tl.spans) REQUIRE(s.drift <= 1e-9);
}

TEST_CASE("damped least squares also solves exact mode") {
  WalkSpec spec;
  spec.steps = 1;
  spec.params.damping = 0.01;
  const Timeline tl = solve_walk(spec);
  for (const Frame& f : tl.frames) REQUIRE(f.ik.residual <= 1e-9 * spec.params.L);
}
