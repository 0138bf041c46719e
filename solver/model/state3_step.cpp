#include "solver/model/state3_step.h"

#include "solver/model/state2_lift.h"

namespace walk {

// ---- State 3: step while the body falls, eqs. (7)–(10) -------------------------------------
void run_step(const State& state, WalkContext& ctx, WalkCursor& cursor) {
  const Params& p = ctx.spec.params;
  const int first = static_cast<int>(ctx.timeline.frames.size());
  const Vec2 start = lift_end(p.L, p.theta1);  // eq. (2): where State 2 left the foot
  const Vec2 end = step_end(p.s);              // eq. (7)
  const Vec2 increment = (end - start) / p.N;
  Vec2 q = angles(leg_of(cursor.pose, state.swing));
  IkReport ik;
  double drift = 0.0;
  for (int i = 0; i <= p.N; ++i) {
    const double alpha = ctx.alphas[static_cast<size_t>(i)];  // eq. (8) or the pendulum
    const StepChain chain{p.L, alpha};
    const Vec2 target = lerp(start, end, static_cast<double>(i) / p.N);
    if (i == 0) {
      describe(chain, q, target, ik);
    } else {
      // The seed's δ is the foot's motion; the falling body also carries the foot, by
      // eq. (9) at the new α with the old angles, so the joints make up the difference.
      const StepChain before{p.L, ctx.alphas[static_cast<size_t>(i - 1)]};
      const Vec2 carried = chain.position(q) - before.position(q);
      q = solve_frame(ctx, chain, q, target, increment - carried, ik);  // eq. (10)
      const Vec2 foot = chain.position(q);
      if (ctx.spec.ik == IkMode::Seed && (foot.y() < 0.0 || i == p.N)) {
        // Touch-down: the open-loop foot may not go through the floor, and it lands on it.
        drift = i == p.N ? (foot - end).norm() / p.L : drift;
        const int steps = ik.iterations;
        q = ik_solve(chain, q, Vec2(foot.x(), 0.0), ctx.ik, &ik);
        ik.iterations += steps;
        ik.target = target;
        ik.residual = (ik.reached - target).norm();
      }
    }
    cursor.pose.hip = cursor.origin + step_hip(p.L, alpha);
    cursor.pose.pitch = kPi / 2 - alpha;
    leg_of(cursor.pose, state.swing) = leg_from(q);
    leg_of(cursor.pose, other(state.swing)) = LegAngles{};  // the rigid stance leg
    emit(state, ctx, cursor, i, p.N, ik, "eq. (9)", i == p.N, true, alpha);
  }
  if (ctx.spec.ik == IkMode::Exact) drift = ik.residual / p.L;
  cursor.alpha1 = ctx.alphas.back();
  cursor.planted = Vec2(ik.reached.x(), 0.0);  // relative to the origin
  close_span(state, ctx, first, drift);
}

}  // namespace walk
