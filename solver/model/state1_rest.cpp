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
  emit(state, ctx, cursor,
       {.i = 0,
        .n = 0,
        .ik = ik,
        .equation = "Fig. 1",
        .planted_swing = true,
        .planted_stance = true});
  // Rest holds the pose the pull-up ended in. Where that was not the rest pose (seed mode's
  // open loop), the figure jumps into it here: the jump is part of the mode's drift.
  const double jump = first > 0
                          ? largest_move(ctx.timeline.frames[static_cast<size_t>(first - 1)].joints,
                                         ctx.timeline.frames.back().joints)
                          : 0.0;
  close_span(state, ctx, first, jump / ctx.spec.params.L);
}

}  // namespace walk
