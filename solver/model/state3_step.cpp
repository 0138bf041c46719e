#include "solver/model/state3_step.h"

#include <algorithm>

#include "solver/base/input_error.h"
#include "solver/model/state2_lift.h"

namespace walk {

// ---- State 3: step while the body falls, eqs. (7)–(10) -------------------------------------
void run_step(const State& state, WalkContext& ctx, WalkCursor& cursor) {
  const Params& p = ctx.spec.params;
  const int first = static_cast<int>(ctx.timeline.frames.size());
  const Vec2 start = lift_end(p.L, p.theta1);  // eq. (2): where State 2 left the foot
  const Vec2 end = step_end(p.s);              // eq. (7)
  const bool seed = ctx.spec.ik == IkMode::Seed;
  Vec2 q = angles(leg_of(cursor.pose, state.swing));
  Vec2 previous = start;
  IkReport ik;
  double drift = 0.0;
  for (int i = 1; i <= p.N; ++i) {
    const double alpha = ctx.alphas[static_cast<size_t>(i)];  // eq. (8) or the pendulum
    const StepChain chain{p.L, alpha};
    // The foot's path is the seed's line from eq. (2) to eq. (7), eased in (easing.h); the
    // body's fall keeps its own clock (eq. 8 at t = i·dt).
    const Vec2 target = lerp(start, end, step_fraction(i, p.N));
    // The seed's δ is the foot's motion; the falling body also carries the foot, by
    // eq. (9) at the new α with the old angles, so the joints make up the difference.
    const StepChain before{p.L, ctx.alphas[static_cast<size_t>(i - 1)]};
    const Vec2 carried = chain.position(q) - before.position(q);
    q = solve_frame(state, ctx, i, p.N, chain, q, target, target - previous - carried, ik,
                    "use a smaller s or a larger theta1");  // eq. (10)
    previous = target;
    // Seed mode's drift is its largest distance from the equation's targets; it includes the
    // touch-down's correction below, which moves the foot by less than that.
    drift = std::max(drift, ik.residual / p.L);
    const Vec2 foot = chain.position(q);
    if (seed && (foot.y() < 0.0 || i == p.N)) {
      // Touch-down: the open-loop foot may not go through the floor, and it lands on it.
      const int steps = ik.iterations;
      q = ik_solve(chain, q, Vec2(foot.x(), 0.0), ctx.ik, &ik);
      ik.iterations += steps;
      const bool landed = ik.residual <= kTargetTolerance * p.L;
      const double hip_x = step_hip(p.L, alpha).x();
      if (!landed || (i == p.N && ik.reached.x() <= hip_x)) {
        throw InputError("seed mode fails its touch-down with N = " + std::to_string(p.N) +
                         ": in " + describe_frame(state, i, p.N) +
                         " the open-loop foot is at x = " + format_number(foot.x(), 4) + " m, " +
                         (landed ? "behind the hip (x = " + format_number(hip_x, 4) +
                                       " m), so the pull-up would walk the body backward"
                                 : "out of the leg's reach of the ground") +
                         " (the target is s = " + format_number(p.s, 4) +
                         " m); use a larger N, or --ik exact");
      }
      ik.target = target;
      ik.residual = (ik.reached - target).norm();
    }
    cursor.pose.hip = cursor.origin + step_hip(p.L, alpha);
    cursor.pose.pitch = kPi / 2 - alpha;
    leg_of(cursor.pose, state.swing) = leg_from(q);
    leg_of(cursor.pose, other(state.swing)) = LegAngles{};  // the rigid stance leg
    emit(state, ctx, cursor,
         {.i = i,
          .n = p.N,
          .ik = ik,
          .equation = "eq. (9)",
          .planted_swing = i == p.N,
          .planted_stance = true,
          .alpha = alpha});
  }
  cursor.alpha1 = ctx.alphas.back();
  cursor.planted = Vec2(ik.reached.x(), 0.0);  // relative to the origin
  close_span(state, ctx, first, drift);
}

}  // namespace walk
