// The seed's four states, each a `State` value run by the state machine (walk.cpp).
// A state emits its frames i = 0 … n into the timeline; its first frame is the pose the
// previous state ended in, so each state ends exactly where the next begins.
#pragma once

#include <vector>

#include "timeline.h"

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

// Appends the state's frames (and its span) to ctx.timeline, advancing the cursor.
void run_state(const State& state, WalkContext& ctx, WalkCursor& cursor);

// The rest pose standing at `origin` (both legs straight, under the hip).
PoseAngles rest_pose(const Params& p, FigureKind figure, const Vec2& origin);

}  // namespace walk
