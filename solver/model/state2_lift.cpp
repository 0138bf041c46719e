#include "solver/model/state2_lift.h"

#include <algorithm>

namespace walk {

// ---- State 2: lift, eqs. (1)–(6) ------------------------------------------------------------
void run_lift(const State& state, WalkContext& ctx, WalkCursor& cursor) {
  const Params& p = ctx.spec.params;
  const int first = static_cast<int>(ctx.timeline.frames.size());
  const LiftChain chain{p.L};
  const Vec2 start = lift_start();           // eq. (1)
  const Vec2 end = lift_end(p.L, p.theta1);  // eq. (2)
  Vec2 q = angles(leg_of(cursor.pose, state.swing));
  Vec2 previous = start;
  IkReport ik;
  double drift = 0.0;
  for (int i = 1; i <= p.N; ++i) {
    // The seed's straight line from eq. (1) to eq. (2), timed by smoothstep (easing.h):
    // δ = (x₁ − x₀)·(v(i/N) − v((i − 1)/N)) instead of the seed's constant (x₁ − x₀)/N.
    const Vec2 target = lerp(start, end, path_fraction(i, p.N));
    q = solve_frame(state, ctx, i, p.N, chain, q, target, target - previous, ik,  // eqs. (5)–(6)
                    "make theta1 at most zeta_max (the lift ends with the knee bent by theta1)");
    previous = target;
    drift = std::max(drift, ik.residual / p.L);
    leg_of(cursor.pose, state.swing) = leg_from(q);
    emit(state, ctx, cursor,
         {.i = i,
          .n = p.N,
          .ik = ik,
          .equation = "eq. (3)",
          .planted_swing = false,
          .planted_stance = true});
  }
  close_span(state, ctx, first, drift);
}

}  // namespace walk
