// State 3 — stepping while the body falls (seed §3.1, Fig. 3).
//
// The stance foot V is the pivot at (0, 0). The body and the stance leg fall together as
// one rigid body: the stance leg makes the angle α with the ground (eq. 8, or the pendulum
// of fall.h), so the hip is at 2L(cos α, sin α) and the body's down axis is pitched forward
// by 90° − α. The swing foot U moves from eq. (2) to eq. (7); its position is eq. (9).
#pragma once

#include <cmath>

#include "solver/model/conventions.h"
#include "solver/model/ik_chain.h"
#include "solver/model/state.h"

namespace walk {

// eq. (7): where the step ends — the swing foot on the ground one step ahead.
inline Vec2 step_end(double s) {
  return {s, 0.0};
}

// The hip during the fall, on the circle of radius 2L about the stance foot.
inline Vec2 step_hip(double L, double alpha) {
  return {2 * L * std::cos(alpha), 2 * L * std::sin(alpha)};
}

// eq. (9), with the y equation the seed leaves out (see docs/errata.md):
//   x = 2L cos α + L sin(θ − (90° − α)) + L sin(θ − (90° − α) − ζ)
//   y = 2L sin α − L cos(θ − (90° − α)) − L cos(θ − (90° − α) − ζ)
inline Vec2 step_foot(double L, double alpha, const Vec2& q) {
  const double phi = q[0] - (kPi / 2 - alpha);  // the thigh's angle from world down
  const double zeta = q[1];
  return {2 * L * std::cos(alpha) + L * std::sin(phi) + L * std::sin(phi - zeta),
          2 * L * std::sin(alpha) - L * std::cos(phi) - L * std::cos(phi - zeta)};
}

// eq. (10)'s Jacobian: ∂(x, y)/∂(θ, ζ) of eq. (9) at fixed α.
inline Mat2 step_jacobian(double L, double alpha, const Vec2& q) {
  const double phi = q[0] - (kPi / 2 - alpha);
  const double zeta = q[1];
  Mat2 J;
  J << L * std::cos(phi) + L * std::cos(phi - zeta), -L * std::cos(phi - zeta),
      L * std::sin(phi) + L * std::sin(phi - zeta), -L * std::sin(phi - zeta);
  return J;
}

// ∂(x, y)/∂α of eq. (9): how the falling body carries the foot at fixed joint angles.
inline Vec2 step_foot_dalpha(double L, double alpha, const Vec2& q) {
  const double phi = q[0] - (kPi / 2 - alpha);
  const double zeta = q[1];
  return {-2 * L * std::sin(alpha) + L * std::cos(phi) + L * std::cos(phi - zeta),
          2 * L * std::cos(alpha) + L * std::sin(phi) + L * std::sin(phi - zeta)};
}

// The chain the IK of eq. (10) inverts in State 3, frozen at one α.
struct StepChain {
  double L;
  double alpha;
  Vec2 position(const Vec2& q) const { return step_foot(L, alpha, q); }
  Mat2 jacobian(const Vec2& q) const { return step_jacobian(L, alpha, q); }
  Vec2 base() const { return step_hip(L, alpha); }
  double first_angle(double psi, double offset) const { return psi + offset + (kPi / 2 - alpha); }
  double direction(const Vec2& d) const { return std::atan2(d.x(), -d.y()); }
};

static_assert(IkChain<StepChain>);

// The step, frame by frame: the foot from eq. (2) to eq. (7) while the body falls by α.
// Also declared in state_info.h, for its row (which cannot include this header).
// NOLINTNEXTLINE(readability-redundant-declaration)
void run_step(const State& state, WalkContext& ctx, WalkCursor& cursor);

}  // namespace walk
