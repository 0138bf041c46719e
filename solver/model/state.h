// What the seed's four states share: a `State` value names one (which state, which step,
// which leg swings), and each state's run_* (state1_rest.h … state4_pullup.h) appends its
// frames i = 1 … n to the timeline. Its i = 0 is the pose the previous state ended in, which
// is already the timeline's last frame: each seam pose is emitted once, so no state starts
// with a still frame (rest, a hold of one frame i = 0, is the only state that repeats a
// pose). Targets move along the seed's paths, eased (easing.h). The state
// machine (state_machine.h) runs the states in order.
#pragma once

#include <string>
#include <vector>

#include "solver/model/easing.h"
#include "solver/model/ik.h"
#include "solver/model/timeline.h"

namespace walk {

struct State {
  StateKind kind = StateKind::Rest;
  int step = 0;
  Side swing = Side::Right;
};

// What carries over from one state to the next.
struct WalkCursor {
  Vec2 origin = Vec2::Zero();   // the step's origin: the stance foot, on the ground
  PoseAngles pose;              // the pose the last frame ended in
  Vec2 planted = Vec2::Zero();  // where the swing foot touched down (end of State 3)
  double alpha1 = kPi / 2;      // the fall's final α (State 3 → State 4)
};

struct WalkContext {
  const WalkSpec& spec;
  IkSettings ik;
  std::vector<double> alphas;  // the fall of State 3, α at t = 0, dt, …, N·dt
  Timeline& timeline;
};

// ---- The pieces every state uses ----------------------------------------------------------

inline LegAngles& leg_of(PoseAngles& pose, Side side) {
  return side == Side::Right ? pose.right : pose.left;
}

inline Vec2 angles(const LegAngles& leg) {
  return {leg.theta, leg.zeta};
}
inline LegAngles leg_from(const Vec2& q) {
  return {q[0], q[1]};
}

inline Vec2 lerp(const Vec2& a, const Vec2& b, double u) {
  return a + u * (b - a);
}

// What a state says of one of its frames, beyond the cursor's pose.
struct FrameFacts {
  int i = 0, n = 0;           // frame i of the state's n (rest: 0 of 0)
  IkReport ik;                // in sagittal coordinates relative to the step origin
  const char* equation = "";  // where the IK target comes from, e.g. "eq. (3)"
  bool planted_swing = false, planted_stance = true;
  double alpha = kPi / 2;  // the support leg's angle with the ground
  double beta = 0.0;       // eq. (13)'s β (pull-up only)
};

// Appends a frame of `state` with the cursor's pose; the IK diagnostics are moved from the
// step origin to the world here.
void emit(const State& state, WalkContext& ctx, const WalkCursor& cursor, const FrameFacts& facts);

// Closes the state's span of frames [first, last frame], with the drift its mode reports.
void close_span(const State& state, WalkContext& ctx, int first, double drift);

// Exact targets are met to this, relative to L; anything worse is refused, never shown.
inline constexpr double kTargetTolerance = 1e-9;

// "the lift (State 2) of step 0, frame 3 of 25": where a refusal happened.
inline std::string describe_frame(const State& state, int i, int n) {
  return describe_frame(state.kind, state.step, i, n);
}

// Refuses (InputError) a frame whose IK missed its target by more than kTargetTolerance·L,
// saying how far the target is from the chain's base against the reach [2L cos(ζmax/2), 2L]
// and what to change (`advice`).
void require_reached(const State& state, const WalkContext& ctx, int i, int n, const char* chain,
                     const Vec2& base, const IkReport& ik, const std::string& advice);

// One IK frame of the seed's scheme or the exact one, for any of the chains: the exact one
// meets the target or refuses the walk.
template <class Chain>
Vec2 solve_frame(const State& state, const WalkContext& ctx, int i, int n, const Chain& chain,
                 const Vec2& q, const Vec2& target, const Vec2& seed_increment, IkReport& report,
                 const std::string& advice) {
  if (ctx.spec.ik == IkMode::Exact) {
    Vec2 next = ik_solve(chain, q, target, ctx.ik, &report);
    require_reached(state, ctx, i, n, "IK", chain.base(), report, advice);
    return next;
  }
  report = IkReport{};
  report.iterations = 1;
  Vec2 next = ik_step(chain, q, seed_increment, ctx.ik, &report);
  describe(chain, next, target, report);
  return next;
}

}  // namespace walk
