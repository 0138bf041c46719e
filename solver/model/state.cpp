#include "solver/model/state.h"

#include <algorithm>

namespace walk {

namespace {

// Arms follow the legs (phase 3); simpler figures keep them at zero.
void swing_arms(const WalkSpec& spec, PoseAngles& pose) {
  if (!traits(spec.figure).arms) return;
  pose.arm_right = arm_for_leg(spec.params, pose.right.theta);
  pose.arm_left = arm_for_leg(spec.params, pose.left.theta);
}

}  // namespace

// Appends one frame of `state` with the cursor's pose; IK diagnostics are in sagittal
// coordinates relative to the step origin and moved to the world here.
void emit(const State& state, WalkContext& ctx, const WalkCursor& cursor, int i, int n, IkReport ik,
          const char* equation, bool planted_swing, bool planted_stance, double alpha,
          double beta) {
  const WalkSpec& spec = ctx.spec;
  Frame f;
  f.index = static_cast<int>(ctx.timeline.frames.size());
  f.step = state.step;
  f.swing = state.swing;
  f.state = state.kind;
  f.frame_in_state = i;
  f.frames_in_state = n + 1;
  f.t = i * spec.params.dt;
  f.time = f.index * spec.params.dt;
  f.alpha = alpha;
  f.beta = beta;
  f.pose = cursor.pose;
  swing_arms(spec, f.pose);
  f.joints = pose_joints(spec.figure, spec.params, f.pose);
  const bool swing_right = state.swing == Side::Right;
  f.planted_right = swing_right ? planted_swing : planted_stance;
  f.planted_left = swing_right ? planted_stance : planted_swing;
  ik.target += cursor.origin;
  ik.reached += cursor.origin;
  f.ik = ik;
  f.equation = equation;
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
  // The largest joint jump into this state: 0 wherever a state starts from the pose the
  // last one ended in; seed mode's drift shows here where it hands over to the rest pose.
  if (first > 0) {
    const Frame& before = ctx.timeline.frames[static_cast<size_t>(first - 1)];
    const Frame& after = ctx.timeline.frames[static_cast<size_t>(first)];
    for (int j = 0; j < kJointCount; ++j) {
      const auto k = static_cast<size_t>(j);
      span.seam = std::max(span.seam, (after.joints[k] - before.joints[k]).norm());
    }
  }
  ctx.timeline.spans.push_back(span);
  ctx.timeline.max_drift = std::max(ctx.timeline.max_drift, drift);
}

}  // namespace walk
