// The analytic Jacobians of eqs. (4), (10) and (14) against central finite differences
// of the position equations (3), (9) and (13), at 1,000 random configurations each.
#include <catch2/catch.hpp>

#include <random>

#include "solver/model/ik_chain.h"
#include "solver/model/state2_lift.h"
#include "solver/model/state3_step.h"
#include "solver/model/state4_pullup.h"

using namespace walk;

namespace {

// Central differences: error O(h²·f''') ≈ 1e-10 for h = 1e-5 on unit-scale trig.
template <class F>
Mat2 numeric_jacobian(F position, const Vec2& q) {
  const double h = 1e-5;
  Mat2 J;
  for (int k = 0; k < 2; ++k) {
    Vec2 dq = Vec2::Zero();
    dq[k] = h;
    J.col(k) = (position(q + dq) - position(q - dq)) / (2 * h);
  }
  return J;
}

template <class Chain>
void check_chain(const char* name, std::mt19937& rng, Chain make) {
  std::uniform_real_distribution<double> angle(-kPi, kPi), bend(0.0, radians(150));
  std::uniform_real_distribution<double> length(0.2, 1.5);
  for (int n = 0; n < 1000; ++n) {
    const double L = length(rng);
    const auto chain = make(L, rng);
    const Vec2 q{angle(rng), bend(rng)};
    const Mat2 analytic = chain.jacobian(q);
    const Mat2 numeric = numeric_jacobian([&](const Vec2& x) { return chain.position(x); }, q);
    INFO(name << " L=" << L << " q=" << q.transpose());
    // Relative to the Jacobian's scale (its entries are O(L)).
    REQUIRE((analytic - numeric).norm() <= 1e-6 * std::max(1.0, analytic.norm()));
  }
}

}  // namespace

TEST_CASE("eq. (4): the lift Jacobian is the derivative of eq. (3)") {
  std::mt19937 rng(1);
  check_chain("lift", rng, [](double L, std::mt19937&) { return LiftChain{L}; });
}

TEST_CASE("eq. (10): the step Jacobian is the derivative of eq. (9) in (theta, zeta)") {
  std::mt19937 rng(2);
  check_chain("step", rng, [](double L, std::mt19937& r) {
    return StepChain{L, std::uniform_real_distribution<double>(radians(30), radians(90))(r)};
  });
}

TEST_CASE("eq. (14): the pull-up Jacobian is the derivative of eq. (13)") {
  std::mt19937 rng(3);
  check_chain("pullup", rng, [](double L, std::mt19937& r) {
    return PullupChain{L, std::uniform_real_distribution<double>(0.1, 2.0)(r)};
  });
}

TEST_CASE("the pitched leg chain's Jacobian is the derivative of its position") {
  std::mt19937 rng(4);
  check_chain("leg", rng, [](double L, std::mt19937& r) {
    std::uniform_real_distribution<double> u(-1, 1);
    return LegChain{L, Vec2(u(r), 1 + u(r)), 0.5 * u(r)};
  });
}

TEST_CASE("eq. (9)'s derivative in alpha matches finite differences") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi), bend(0, 2.5), fall(0.5, 1.57);
  for (int n = 0; n < 1000; ++n) {
    const double L = 0.5, alpha = fall(rng), h = 1e-6;
    const Vec2 q{angle(rng), bend(rng)};
    const Vec2 numeric = (step_foot(L, alpha + h, q) - step_foot(L, alpha - h, q)) / (2 * h);
    REQUIRE((step_foot_dalpha(L, alpha, q) - numeric).norm() <= 1e-6);
  }
}

TEST_CASE("eq. (9) at alpha = 90 degrees is eq. (3): the upright body is the lift's") {
  // At α = 90° the hip is at (0, 2L) and the pitch 90° − α is 0, so the two coincide.
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> angle(-kPi, kPi), bend(0, 2.5);
  for (int n = 0; n < 1000; ++n) {
    const Vec2 q{angle(rng), bend(rng)};
    REQUIRE((step_foot(0.7, kPi / 2, q) - lift_foot(0.7, q)).norm() < 1e-12);
  }
}

TEST_CASE("the general leg chain reproduces eqs. (3) and (9)") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi), bend(0, 2.5), fall(0.5, 1.57);
  for (int n = 0; n < 1000; ++n) {
    const double L = 0.45, alpha = fall(rng);
    const Vec2 q{angle(rng), bend(rng)};
    REQUIRE((LegChain{L, Vec2(0, 2 * L), 0}.position(q) - lift_foot(L, q)).norm() < 1e-12);
    REQUIRE((LegChain{L, step_hip(L, alpha), kPi / 2 - alpha}.position(q) - step_foot(L, alpha, q))
                .norm() < 1e-12);
  }
}
