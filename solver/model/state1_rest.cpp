#include "solver/model/state1_rest.h"

#include <algorithm>

#include "solver/model/state2_lift.h"

namespace walk {

PoseAngles rest_pose(const Params& p, const Vec2& origin) {
  PoseAngles pose;
  pose.hip = origin + Vec2(0.0, 2 * p.L);
  return pose;
}

void run_rest(const State& state, WalkContext& ctx, WalkCursor& cursor) {
  const int first = static_cast<int>(ctx.timeline.frames.size());
  cursor.pose = rest_pose(ctx.spec.params, cursor.origin);
  IkReport ik;
  describe(LiftChain{ctx.spec.params.L}, Vec2::Zero(), lift_start(), ik);
  emit(state, ctx, cursor, 0, 0, ik, "Fig. 1", true, true);
  // Rest holds the pose the pull-up ended in. Where that was not the rest pose (seed mode's
  // open loop), the figure jumps into it here: the jump is part of the mode's drift.
  double jump = 0.0;
  if (first > 0) {
    const Joints& before = ctx.timeline.frames[static_cast<size_t>(first - 1)].joints;
    const Joints& after = ctx.timeline.frames.back().joints;
    for (size_t k = 0; k < before.size(); ++k) {
      jump = std::max(jump, (after[k] - before[k]).norm());
    }
  }
  close_span(state, ctx, first, jump / ctx.spec.params.L);
}

}  // namespace walk
