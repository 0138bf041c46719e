#include "solver/model/state4_pullup.h"

#include <algorithm>
#include <cmath>

#include "solver/model/ik_chain.h"

namespace walk {

// Phase 1: the frames the dragged stick needs to come in by dtheta4 a frame from the
// fall's pitch, 90° − α₁ (at least the hip's N). The frame cap (state_machine.cpp) reads it
// before solving.
int pullup_frames(const Params& p, bool trailing_knee, double alpha1) {
  if (trailing_knee) return p.N;
  const double frames = std::ceil((kPi / 2 - alpha1) / p.dtheta4 - 1e-9);
  return static_cast<int>(std::clamp(frames, static_cast<double>(p.N), 1e9));
}

// ---- State 4: pull up, eqs. (11)–(14) --------------------------------------------------------
void run_pullup(const State& state, WalkContext& ctx, WalkCursor& cursor) {
  const Params& p = ctx.spec.params;
  const FigureTraits& t = traits(ctx.spec.figure);
  const int first = static_cast<int>(ctx.timeline.frames.size());
  const double s_landed = cursor.planted.x();  // = s, up to the seed mode's drift
  const PullupChain chain{p.L, s_landed};
  const Vec2 start = pullup_start(p.L, cursor.alpha1);  // eq. (11)
  const Vec2 end = pullup_end(p.L, s_landed);           // eq. (12)
  const double pitch0 = kPi / 2 - cursor.alpha1;

  const LegAngles swing0 = leg_of(cursor.pose, state.swing);
  Vec2 q{beta_from_thigh(swing0.theta - pitch0, swing0.zeta), swing0.zeta};
  const Side trailing = other(state.swing);
  const bool trailing_knee = trailing == Side::Right || t.left_knee;
  const int n = pullup_frames(p, trailing_knee, cursor.alpha1);
  Vec2 q_trail = angles(leg_of(cursor.pose, trailing));

  Vec2 previous = start;
  IkReport ik;
  double drift = 0.0;
  double held_trail = kPi;  // phase 1: the stick's last angle
  for (int i = 1; i <= n; ++i) {
    // The hip's path is the seed's line from eq. (11) to eq. (12), timed by smoothstep.
    const double u = path_fraction(i, p.N);
    const Vec2 target = lerp(start, end, u);
    if (i <= p.N) {
      q = solve_frame(state, ctx, i, n, chain, q, target, target - previous, ik,  // eq. (14)
                      "use a smaller s or a larger zeta_max");
      drift = std::max(drift, ik.residual / p.L);
    }
    previous = target;
    const Vec2 hip = chain.position(q);  // eq. (13)
    const double pitch = pitch0 * (1 - u);
    cursor.pose.hip = cursor.origin + hip;
    cursor.pose.pitch = pitch;
    leg_of(cursor.pose, state.swing) = {thigh_from_beta(q[0], q[1]) + pitch, q[1]};

    bool trailing_planted = false;
    if (trailing_knee) {
      // Phase 2+: the trailing foot goes from where it stood (the origin) to beside the
      // planted foot on the hip's clock u, along the ground's line lifted by an arc of
      // height `clearance`: foot = (u·s, clearance·sin²(πu)). Its leg then starts as the
      // straight stance leg and ends straight under the hip; the foot→hip vector is the
      // blend (1 − u)·(start) + u·(end − planted) of two vectors of length 2L, so it stays
      // within reach, and the knee bends like √(1 − reach) ∝ u, smoothly (easing.h).
      const Vec2 foot{u * s_landed, p.clearance * std::pow(std::sin(kPi * u), 2)};
      IkReport trail;
      const LegChain leg{p.L, hip, pitch};
      q_trail = ik_solve(leg, q_trail, foot, ctx.ik, &trail);
      require_reached(state, ctx, i, n, "trailing foot's", hip, trail,
                      "make clearance smaller or zeta_max larger");
      ik.limited = ik.limited || trail.limited;
      leg_of(cursor.pose, trailing) = leg_from(q_trail);
      // Down again at i = N; with N = 1 it moved a whole step in that one frame, so it is
      // not "planted" (unmoved) until the rest that follows.
      trailing_planted = i == p.N && p.N > 1;
    } else {
      // Phase 1: θ falls by dtheta4 a frame to 0 — but a foot may not dig into the ground
      // while the hip is low (erratum), so the stick is held at the angle at which its
      // foot touches y = 0 and drags along it: cos θ ≤ y_hip / 2L.
      const double scheduled = std::max(0.0, pitch0 - i * p.dtheta4);
      // (The hip's height is exact to 1e-12·L; that much is not read as a lowered hip.)
      const double height = (hip.y() + 1e-12 * p.L) / (2 * p.L);
      const double touching = std::acos(std::clamp(height, -1.0, 1.0));
      const double theta_trail = std::max(scheduled, touching);
      // Seed mode's hip may end below 2L (its drift): then the stick stops where it touches
      // the ground, and the state ends instead of holding still frames.
      if (i > p.N && theta_trail >= held_trail) break;
      held_trail = theta_trail;
      leg_of(cursor.pose, trailing) = {-theta_trail + pitch, 0.0};
    }
    // α is the support leg's angle with the ground ahead of its foot, as in State 3; the
    // support is now the planted swing leg, behind which the hip rises to 90°.
    const double support = std::atan2(hip.y(), hip.x() - s_landed);
    emit(state, ctx, cursor,
         {.i = i,
          .n = n,
          .ik = ik,
          .equation = "eq. (13)",
          .planted_swing = true,
          .planted_stance = trailing_planted,
          .alpha = support,
          .beta = q[0]});
  }
  // A stick that stopped early ends the state early: the frames know their count only now.
  const int last = static_cast<int>(ctx.timeline.frames.size()) - 1;
  for (int k = first; k <= last; ++k) {
    ctx.timeline.frames[static_cast<size_t>(k)].frames_in_state = last - first + 1;
  }
  close_span(state, ctx, first, drift);
  cursor.origin += Vec2(s_landed, 0.0);
}

}  // namespace walk
