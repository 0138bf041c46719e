// The fall of State 3: eq. (8) and the gravity-driven pendulum it stands in for.
#include <catch2/catch.hpp>

#include <cmath>

#include "solver/model/fall.h"

using namespace walk;

TEST_CASE("eq. (8): alpha = c2 t^2 + c1 t + c0 at t = 0, dt, ..., N dt") {
  // Defaults: c0 = 90°, c1 = −30°/s, c2 = −12°/s², dt = 0.02 s, N = 25 → T = 0.5 s and
  // α₁ = 90 − 30·0.5 − 12·0.25 = 72°. Mid-way (t = 0.26 s, i = 13): 90 − 7.8 − 0.8112 = 81.3888°.
  const Params p;
  const auto alphas = fall_angles(p, FallModel::Quadratic);
  REQUIRE(alphas.size() == 26);
  CHECK(degrees(alphas.front()) == Approx(90.0));
  CHECK(degrees(alphas[13]) == Approx(81.3888).epsilon(1e-12));
  CHECK(degrees(alphas.back()) == Approx(72.0).epsilon(1e-12));
}

TEST_CASE("pendulum: the moment of inertia and first moment of the rest pose") {
  // Body 40 kg sphere r = 0.3 at 1 m: I = 0.4·40·0.09 + 40·1² = 41.44; legs 2 × 10 kg rods
  // of 1 m about their end: 2·10·1/3 = 6.6667. M·r = 40·1 + 2·10·0.5 = 50 kg·m.
  const PendulumBody body = pendulum_body(Params{});
  CHECK(body.inertia == Approx(41.44 + 20.0 / 3));
  CHECK(body.moment == Approx(50.0));
}

TEST_CASE("pendulum conserves energy to 1e-6 relative over a fall with no contact") {
  Params p;
  const PendulumBody body = pendulum_body(p);
  FallState state{p.c0, p.c1};
  const double e0 = pendulum_energy(body, state);
  double worst = 0;
  // 2 s of free fall (well past the step's 0.5 s) until α drops to about 10°.
  for (int i = 0; i < 100 && state.alpha > radians(10); ++i) {
    state = pendulum_advance(body, state, p.dt);
    worst = std::max(worst, std::abs(pendulum_energy(body, state) - e0) / std::abs(e0));
  }
  CHECK(state.alpha < radians(60));  // it really fell
  CHECK(worst < 1e-6);
}

TEST_CASE("pendulum near upright grows like sinh, the linearised solution") {
  // With φ = 90° − α small, I φ'' = g M r φ, so φ = (ω₀/λ) sinh(λ t), λ = √(g M r / I).
  Params p;
  p.c1 = radians(-0.01);  // a tiny push so φ stays small for 0.5 s
  const PendulumBody body = pendulum_body(p);
  const double lambda = std::sqrt(body.gravity * body.moment / body.inertia);
  const auto alphas = fall_angles(p, FallModel::Pendulum);
  for (int i = 0; i <= p.N; ++i) {
    const double t = i * p.dt;
    const double phi = radians(0.01) / lambda * std::sinh(lambda * t);
    REQUIRE(kPi / 2 - alphas[static_cast<size_t>(i)] == Approx(phi).epsilon(1e-4).margin(1e-12));
  }
}

TEST_CASE("eq. (8) is the pendulum's Taylor series when c2 = alpha''(0)/2") {
  // At α = 90°, cos α = 0 so α''(0) = 0: with c2 = 0 the two agree to O(t³) at first.
  Params p;
  p.c2 = 0.0;
  const auto quadratic = fall_angles(p, FallModel::Quadratic);
  const auto pendulum = fall_angles(p, FallModel::Pendulum);
  // α''' (0) = g M r sin α · α'/I·α' ... the gap after one frame is tiny against the step.
  CHECK(std::abs(quadratic[1] - pendulum[1]) < 1e-5);
  CHECK(std::abs(quadratic[p.N] - pendulum[p.N]) > 1e-3);  // and they part later
}
