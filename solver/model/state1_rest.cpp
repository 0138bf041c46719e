#include "solver/model/state1_rest.h"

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
  close_span(state, ctx, first, 0.0);
}

}  // namespace walk
