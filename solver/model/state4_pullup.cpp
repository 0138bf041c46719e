#include "solver/model/state4_pullup.h"

#include <algorithm>
#include <cmath>

#include "solver/model/ik_chain.h"

namespace walk {

// ---- State 4: pull up, eqs. (11)–(14) --------------------------------------------------------
void run_pullup(const State& state, WalkContext& ctx, WalkCursor& cursor) {
  const Params& p = ctx.spec.params;
  const FigureTraits& t = traits(ctx.spec.figure);
  const int first = static_cast<int>(ctx.timeline.frames.size());
  const double s_landed = cursor.planted.x();  // = s, up to the seed mode's drift
  const PullupChain chain{p.L, s_landed};
  const Vec2 start = pullup_start(p.L, cursor.alpha1);  // eq. (11)
  const Vec2 end = pullup_end(p.L, s_landed);           // eq. (12)
  const Vec2 increment = (end - start) / p.N;
  const double pitch0 = kPi / 2 - cursor.alpha1;

  const LegAngles swing0 = leg_of(cursor.pose, state.swing);
  Vec2 q{beta_from_thigh(swing0.theta - pitch0, swing0.zeta), swing0.zeta};
  const Side trailing = other(state.swing);
  const bool trailing_knee = trailing == Side::Right || t.left_knee;
  // Phase 1: the dragged stick's angle behind the vertical, pulled in by dtheta4 a frame.
  Vec2 q_trail = angles(leg_of(cursor.pose, trailing));
  // Phase 2+: the trailing leg as the vector from its foot to the hip, from where it stood
  // (the stance spot) to where it lands (beside the planted foot).
  const Vec2 leg_from_start = start - Vec2::Zero();
  const Vec2 leg_at_end = end - cursor.planted;

  IkReport ik;
  for (int i = 0;; ++i) {
    const bool hip_moving = i <= p.N;
    const double u = std::min(1.0, static_cast<double>(i) / p.N);
    const Vec2 target = lerp(start, end, u);
    if (i > 0 && hip_moving) q = solve_frame(ctx, chain, q, target, increment, ik);  // eq. (14)
    if (i == 0) describe(chain, q, target, ik);
    const Vec2 hip = chain.position(q);  // eq. (13)
    const double pitch = pitch0 * (1 - u);
    cursor.pose.hip = cursor.origin + hip;
    cursor.pose.pitch = pitch;
    leg_of(cursor.pose, state.swing) = {thigh_from_beta(q[0], q[1]) + pitch, q[1]};

    bool trailing_planted = i == 0;
    double scheduled = 0.0;
    if (trailing_knee) {
      // Phase 2+: the trailing leg bends and then stretches. It starts as the straight
      // stance leg and ends straight under the hip, both at full reach 2L, where the knee
      // bend ζ = 2 acos(r/2L) grows like √(distance from full reach). So the foot→hip vector
      // eases between its two ends with smoothstep v(u) = 3u² − 2u³ (r leaves and regains
      // 2L quadratically: the knee bends and straightens smoothly, with no snap), while the
      // hip's own path stays the seed's straight line; the foot rises by a clearance arc
      // clearance·sin²(πu) and never goes below y = 0. The reach stays ≤ 2L: |(1 − v)·start
      // + v·end| ≤ 2L for two vectors of length 2L whose blend bends toward the hip.
      const double v = u * u * (3 - 2 * u);
      const double arc = p.clearance * std::pow(std::sin(kPi * u), 2);
      Vec2 foot = target - ((1 - v) * leg_from_start + v * leg_at_end) + Vec2(0.0, arc);
      foot.y() = std::max(foot.y(), 0.0);
      q_trail = ik_solve(LegChain{p.L, hip, pitch}, q_trail, foot, ctx.ik);
      leg_of(cursor.pose, trailing) = leg_from(q_trail);
      trailing_planted = i == 0 || u >= 1.0;
    } else {
      // Phase 1: θ falls by dtheta4 a frame to 0 — but a foot may not dig into the ground
      // while the hip is low (erratum), so the stick is held at the angle at which its
      // foot touches y = 0 and drags along it: cos θ ≤ y_hip / 2L.
      scheduled = std::max(0.0, pitch0 - i * p.dtheta4);
      // (The hip's height is exact to 1e-12·L; that much is not read as a lowered hip.)
      const double height = (hip.y() + 1e-12 * p.L) / (2 * p.L);
      const double touching = std::acos(std::clamp(height, -1.0, 1.0));
      const double theta_trail = std::max(scheduled, touching);
      leg_of(cursor.pose, trailing) = {-theta_trail + pitch, 0.0};
    }
    const bool done = !hip_moving || i == p.N;
    const bool trail_done = trailing_knee || scheduled <= 0.0;
    const int n_estimate = std::max(i, p.N);
    // α is the support leg's angle with the ground ahead of its foot, as in State 3; the
    // support is now the planted swing leg, behind which the hip rises to 90°.
    const double support = std::atan2(hip.y(), hip.x() - s_landed);
    emit(state, ctx, cursor, i, n_estimate, ik, "eq. (13)", true, trailing_planted, support, q[0]);
    if (done && trail_done) break;
  }
  // The frame count of State 4 is known only now (the dragged leg may need extra frames).
  const int last = static_cast<int>(ctx.timeline.frames.size()) - 1;
  for (int k = first; k <= last; ++k) {
    ctx.timeline.frames[static_cast<size_t>(k)].frames_in_state = last - first + 1;
  }
  close_span(state, ctx, first, ik.residual / p.L);
  cursor.origin += Vec2(s_landed, 0.0);
}

}  // namespace walk
