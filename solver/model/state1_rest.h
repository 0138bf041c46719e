// State 1 — rest (seed §3.1, Fig. 1): the figure stands, both legs straight under the hip.
// A walk starts and ends here, and each step ends in it shifted by s.
#pragma once

#include "solver/model/state.h"

namespace walk {

// The rest pose standing at `origin` (both legs straight, under the hip).
PoseAngles rest_pose(const Params& p, const Vec2& origin);

// One frame of rest: the rest pose at the cursor's origin.
// Also declared in state_info.h, for its row (which cannot include this header).
// NOLINTNEXTLINE(readability-redundant-declaration)
void run_rest(const State& state, WalkContext& ctx, WalkCursor& cursor);

}  // namespace walk
