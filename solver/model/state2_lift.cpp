#include "solver/model/state2_lift.h"

namespace walk {

// ---- State 2: lift, eqs. (1)–(6) ------------------------------------------------------------
void run_lift(const State& state, WalkContext& ctx, WalkCursor& cursor) {
  const Params& p = ctx.spec.params;
  const int first = static_cast<int>(ctx.timeline.frames.size());
  const LiftChain chain{p.L};
  const Vec2 start = lift_start();             // eq. (1)
  const Vec2 end = lift_end(p.L, p.theta1);    // eq. (2)
  const Vec2 increment = (end - start) / p.N;  // δx = (x₁ − x₀)/N, δy = (y₁ − y₀)/N
  Vec2 q = angles(leg_of(cursor.pose, state.swing));
  IkReport ik;
  for (int i = 0; i <= p.N; ++i) {
    const Vec2 target = lerp(start, end, static_cast<double>(i) / p.N);
    if (i == 0) {
      describe(chain, q, target, ik);
    } else {
      q = solve_frame(ctx, chain, q, target, increment, ik);  // eqs. (5)–(6)
    }
    leg_of(cursor.pose, state.swing) = leg_from(q);
    emit(state, ctx, cursor, i, p.N, ik, "eq. (3)", i == 0, true);
  }
  close_span(state, ctx, first, ik.residual / p.L);
}

}  // namespace walk
