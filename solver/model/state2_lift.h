// State 2 — lifting the swing leg (seed §3.1, Fig. 2).
//
// Coordinates are sagittal and relative to the step's origin: the stance foot at (0, 0),
// the hip at (0, 2L), the body upright. The foot U moves from eq. (1) to eq. (2) while the
// hip stays put; (θ, ζ) follow from inverting eq. (3) with its Jacobian, eq. (4).
#pragma once

#include <cmath>

#include "solver/model/conventions.h"
#include "solver/model/ik_chain.h"
#include "solver/model/state.h"

namespace walk {

// eq. (1): where the lift starts — the foot on the ground under the hip.
inline Vec2 lift_start() {
  return {0.0, 0.0};
}

// eq. (2): where the lift ends — thigh at θ₁, shin hanging straight down (θ = ζ = θ₁).
//   x₁ = L sin θ₁,  y₁ = 2L − L cos θ₁ − L
inline Vec2 lift_end(double L, double theta1) {
  return {L * std::sin(theta1), 2 * L - L * std::cos(theta1) - L};
}

// eq. (3): the foot U from the hip angle θ = q[0] and the knee bend ζ = q[1].
//   x = L sin θ + L sin(θ − ζ),  y = 2L − L cos θ − L cos(θ − ζ)
inline Vec2 lift_foot(double L, const Vec2& q) {
  const double theta = q[0], zeta = q[1];
  return {L * std::sin(theta) + L * std::sin(theta - zeta),
          2 * L - L * std::cos(theta) - L * std::cos(theta - zeta)};
}

// eq. (4): J = ∂(x, y)/∂(θ, ζ) of eq. (3).
inline Mat2 lift_jacobian(double L, const Vec2& q) {
  const double theta = q[0], zeta = q[1];
  Mat2 J;
  J << L * std::cos(theta) + L * std::cos(theta - zeta), -L * std::cos(theta - zeta),
      L * std::sin(theta) + L * std::sin(theta - zeta), -L * std::sin(theta - zeta);
  return J;
}

// The chain the IK of eqs. (5)–(6) inverts in State 2.
struct LiftChain {
  double L;
  Vec2 position(const Vec2& q) const { return lift_foot(L, q); }
  Mat2 jacobian(const Vec2& q) const { return lift_jacobian(L, q); }
  Vec2 base() const { return {0.0, 2 * L}; }  // the hip
  // Angle-space of the chain: the foot is base + 2L cos(ζ/2) · down_rotated(θ − ζ/2).
  double first_angle(double psi, double offset) const { return psi + offset; }
  double direction(const Vec2& d) const { return std::atan2(d.x(), -d.y()); }
};

static_assert(IkChain<LiftChain>);

// The lift, frame by frame: the foot from eq. (1) to eq. (2) in N steps, the hip still.
// Also declared in state_info.h, for its row (which cannot include this header).
// NOLINTNEXTLINE(readability-redundant-declaration)
void run_lift(const State& state, WalkContext& ctx, WalkCursor& cursor);

}  // namespace walk
