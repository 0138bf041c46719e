// Phase 4 — a person's walk, grown from the seed's machinery (docs/natural.md).
//
// The seed takes turns: the body stands, lifts a leg, falls, pulls itself up. A person's
// states overlap: the swing leg swings while the body vaults over the stance leg, and
// between one heel strike and the other foot's toe-off both feet are on the ground (double
// support). The same tools do it — IK on foot targets, states, a state machine — with:
//
//  * a clock from physics (natural_timing.h, eqs. N1–N3, N5): speed and stride from the
//    Froude number, the hip's speed from the inverted pendulum's energy;
//  * the hip's height (eq. N4): the pendulum's vault, lowest at heel strike, highest with
//    the hip over the stance ankle,
//        y(x) = y_stand − A·sin²(πx/S),   y_stand − A = the hip at heel strike;
//  * feet with Perry's three rockers (eq. N6): the foot rolls on its heel after heel strike,
//    stands flat, and rolls on its toe when the leg can no longer reach its flat ankle,
//    with the knee at kStanceKnee, bending to kToeOffKnee through double support;
//  * a swing (eq. N7): the ankle from toe-off to heel strike on a cubic, lifted by H·sin²,
//    with H the lift that makes the knee's peak knee_swing;
//  * both legs solved by the exact IK of eqs. (3)–(6) from the moving hip (eq. N8), and the
//    arms by arm_swing.h (eq. N9).
//
// A K-step walk starts standing, takes a first step from the feet side by side, K − 2 steps
// of a steady gait, and a closing step that sets the last foot down beside the other.
#pragma once

#include "solver/model/conventions.h"
#include "solver/model/ik_chain.h"
#include "solver/model/state2_lift.h"
#include "solver/model/timeline.h"

namespace walk {

// The knee in stance, from Perry & Burnfield, Gait Analysis (2nd ed., 2010), ch. 9 (knee):
// about 5° at heel strike and again late in stance, 40° at toe-off (we take 35°, as the
// flat-footed figure's foot rolls less).
inline constexpr double kStanceKnee = radians(5);
inline constexpr double kToeOffKnee = radians(35);
// The foot at heel strike: toe up by this much (the heel rocker rolls it down to flat).
inline constexpr double kHeelStrikePitch = radians(15);
// Share of a stride the heel rocker takes (foot flat by about 10 % of the cycle, Perry).
inline constexpr double kHeelRocker = 0.1;

// eq. (N8): the leg from a hip anywhere — eq. (3) moved from (0, 2L) to `hip`; its
// Jacobian is eq. (4)'s.
struct HipChain {
  double L;
  Vec2 hip;
  Vec2 position(const Vec2& q) const { return hip - Vec2(0, 2 * L) + lift_foot(L, q); }
  Mat2 jacobian(const Vec2& q) const { return lift_jacobian(L, q); }
  Vec2 base() const { return hip; }
  double first_angle(double psi, double offset) const { return psi + offset; }
  double direction(const Vec2& d) const { return std::atan2(d.x(), -d.y()); }
};
static_assert(IkChain<HipChain>);

// The standing hip height of the natural gait: the knees at kStanceKnee over flat feet.
double standing_hip_height(const Params& p);

// Checks what needs no solving (figure, IK mode, steps, the knee's range, the feet).
void validate_natural_walk(const WalkSpec& spec);

// Solves a natural walk (spec.gait == Gait::Natural); calls validate_natural_walk first.
Timeline solve_natural_walk(const WalkSpec& spec);

}  // namespace walk
