#include "solver/model/state.h"

#include <algorithm>
#include <cmath>

#include "solver/base/input_error.h"

namespace walk {

// Appends a frame of `state` with the cursor's pose; the IK diagnostics are moved from the
// step origin to the world here. The arms are set once the whole walk is known
// (arm_swing.h), and the joints with them.
void emit(const State& state, WalkContext& ctx, const WalkCursor& cursor, const FrameFacts& facts) {
  const WalkSpec& spec = ctx.spec;
  Frame f;
  f.index = static_cast<int>(ctx.timeline.frames.size());
  f.step = state.step;
  f.swing = state.swing;
  f.state = state.kind;
  f.frame_in_state = facts.i;
  f.frames_in_state = std::max(facts.n, 1);
  f.t = facts.i * spec.params.dt;
  f.time = f.index * spec.params.dt;
  f.alpha = facts.alpha;
  f.beta = facts.beta;
  f.pose = cursor.pose;
  f.joints = pose_joints(spec.figure, spec.params, f.pose);  // again with the arms, later
  const bool swing_right = state.swing == Side::Right;
  f.planted_right = swing_right ? facts.planted_swing : facts.planted_stance;
  f.planted_left = swing_right ? facts.planted_stance : facts.planted_swing;
  // The seed's point feet are flat on the ground or in the air.
  f.contact_right = f.planted_right ? Contact::Flat : Contact::Swing;
  f.contact_left = f.planted_left ? Contact::Flat : Contact::Swing;
  f.ik = facts.ik;
  f.ik.target += cursor.origin;
  f.ik.reached += cursor.origin;
  f.equation = facts.equation;
  ctx.timeline.frames.push_back(f);
}

void close_span(const State& state, WalkContext& ctx, int first, double drift) {
  StateSpan span;
  span.step = state.step;
  span.swing = state.swing;
  span.state = state.kind;
  span.first = first;
  span.last = static_cast<int>(ctx.timeline.frames.size()) - 1;
  span.drift = drift;
  ctx.timeline.spans.push_back(span);
  ctx.timeline.max_drift = std::max(ctx.timeline.max_drift, drift);
}

void require_reached(const State& state, const WalkContext& ctx, int i, int n, const char* chain,
                     const Vec2& base, const IkReport& ik, const std::string& advice) {
  const Params& p = ctx.spec.params;
  if (ik.residual <= kTargetTolerance * p.L) return;
  const double distance = (ik.target - base).norm();
  throw InputError("no exact solution: in " + describe_frame(state, i, n) + " the " + chain +
                   " target is " + format_number(distance, 4) +
                   " m from its base, outside the leg's reach [2L cos(zeta_max/2), 2L] = [" +
                   format_number(2 * p.L * std::cos(p.zeta_max / 2), 4) + ", " +
                   format_number(2 * p.L, 4) + "] m (missed by " + format_number(ik.residual, 3) +
                   " m); " + advice);
}

}  // namespace walk
