// The IK chain: what the solver (ik.h) needs of a two-link chain, as a C++20 concept, and
// the general leg chain.
//
// A chain maps its two angles q = (first, second) to the point it moves (position, the
// forward kinematics: eq. (3), (9) or (13)) and gives that map's Jacobian (eq. (4) and its
// kin); base() is the fixed end, and first_angle/direction turn the analytic law-of-cosines
// solution (two_link_ik.h) back into the chain's own angles. Each state's chain
// (LiftChain, StepChain, PullupChain in state2_lift.h … state4_pullup.h) is one.
//
// LegChain is a leg hung from a hip that may be anywhere and a body that may be
// pitched: the foot is hip + L·down(θ − pitch) + L·down(θ − pitch − ζ). Eq. (3) is this with
// the hip at (0, 2L) and no pitch, eq. (9) with the hip on the fall's circle and pitch
// 90° − α. The state machine uses it for the phase-2 trailing leg in the pull-up, which
// the seed gives no equation of its own.
#pragma once

#include <cmath>
#include <concepts>

#include "solver/model/conventions.h"

namespace walk {

template <class C>
concept IkChain = requires(const C& chain, const Vec2& q, const Vec2& d, double angle) {
  { chain.position(q) } -> std::convertible_to<Vec2>;
  { chain.jacobian(q) } -> std::convertible_to<Mat2>;
  { chain.base() } -> std::convertible_to<Vec2>;
  { chain.first_angle(angle, angle) } -> std::convertible_to<double>;
  { chain.direction(d) } -> std::convertible_to<double>;
};

struct LegChain {
  double L;
  Vec2 hip;
  double pitch;
  Vec2 position(const Vec2& q) const {
    return hip + L * down_rotated(q[0] - pitch) + L * down_rotated(q[0] - pitch - q[1]);
  }
  Mat2 jacobian(const Vec2& q) const {
    const double thigh = q[0] - pitch, shin = q[0] - pitch - q[1];
    Mat2 J;
    J << L * std::cos(thigh) + L * std::cos(shin), -L * std::cos(shin),
        L * std::sin(thigh) + L * std::sin(shin), -L * std::sin(shin);
    return J;
  }
  Vec2 base() const { return hip; }
  double first_angle(double psi, double offset) const { return psi + offset + pitch; }
  double direction(const Vec2& d) const { return std::atan2(d.x(), -d.y()); }
};

static_assert(IkChain<LegChain>);

}  // namespace walk
