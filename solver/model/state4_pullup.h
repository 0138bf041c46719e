// State 4 — pulling up (seed §3.1, Fig. 4).
//
// The swing foot U is now planted at (s, 0) and the chain is read from the foot up: the
// shin leaves the ground at angle β (measured from the backward horizontal) and the thigh
// at β − ζ. The hip R moves from eq. (11) to eq. (12); (β, ζ) follow from inverting
// eq. (13). (The seed says the Jacobian comes from eq. (14); it comes from (13).)
#pragma once

#include <cmath>

#include "solver/model/conventions.h"
#include "solver/model/ik_chain.h"
#include "solver/model/state.h"

namespace walk {

// eq. (11): where the pull-up starts — the hip where the fall left it, at α₁.
inline Vec2 pullup_start(double L, double alpha1) {
  return {2 * L * std::cos(alpha1), 2 * L * std::sin(alpha1)};
}

// eq. (12): where it ends — the hip upright over the planted foot.
inline Vec2 pullup_end(double L, double s) {
  return {s, 2 * L};
}

// eq. (13): the hip R from β = q[0] and ζ = q[1], the foot fixed at (s, 0).
//   x = s − L cos β − L cos(β − ζ),  y = L sin β + L sin(β − ζ)
inline Vec2 pullup_hip(double L, double s, const Vec2& q) {
  const double beta = q[0], zeta = q[1];
  return {s - L * std::cos(beta) - L * std::cos(beta - zeta),
          L * std::sin(beta) + L * std::sin(beta - zeta)};
}

// eq. (14)'s Jacobian: ∂(x, y)/∂(β, ζ) of eq. (13).
inline Mat2 pullup_jacobian(double L, const Vec2& q) {
  const double beta = q[0], zeta = q[1];
  Mat2 J;
  J << L * std::sin(beta) + L * std::sin(beta - zeta), -L * std::sin(beta - zeta),
      L * std::cos(beta) + L * std::cos(beta - zeta), -L * std::cos(beta - zeta);
  return J;
}

// β from the leg's joint angles: the thigh's world angle θ' (from down, forward positive)
// and ζ. The shin points from the foot to the knee at 90° − θ' + ζ above the backward
// horizontal, so β = 90° − θ' + ζ (and the upright leg has β = 90°).
inline double beta_from_thigh(double thigh_world, double zeta) {
  return kPi / 2 - thigh_world + zeta;
}
inline double thigh_from_beta(double beta, double zeta) {
  return kPi / 2 - beta + zeta;
}

// The chain the IK of eq. (14) inverts in State 4.
struct PullupChain {
  double L;
  double s;
  Vec2 position(const Vec2& q) const { return pullup_hip(L, s, q); }
  Mat2 jacobian(const Vec2& q) const { return pullup_jacobian(L, q); }
  Vec2 base() const { return {s, 0.0}; }  // the planted foot
  double first_angle(double psi, double offset) const { return psi + offset; }
  // The hip is base + 2L cos(ζ/2) · (−cos(β − ζ/2), sin(β − ζ/2)).
  double direction(const Vec2& d) const { return std::atan2(d.y(), -d.x()); }
};

static_assert(IkChain<PullupChain>);

// How many frames the pull-up takes: N for the hip, more when the phase-1 dragged stick
// (pulled in by dtheta4 a frame) needs them.
// Also declared in state_info.h, for its row (which cannot include this header).
// NOLINTNEXTLINE(readability-redundant-declaration)
int pullup_frames(const Params& p, bool trailing_knee, double alpha1);

// The pull-up, frame by frame: the hip from eq. (11) to eq. (12) over the planted foot, the
// trailing leg brought up beside it.
// Also declared in state_info.h, for its row (which cannot include this header).
// NOLINTNEXTLINE(readability-redundant-declaration)
void run_pullup(const State& state, WalkContext& ctx, WalkCursor& cursor);

}  // namespace walk
