#include "states.h"

#include <algorithm>
#include <cmath>

#include "leg_chain.h"
#include "lift.h"
#include "pullup.h"
#include "step.h"

namespace walk {

namespace {

LegAngles& leg_of(PoseAngles& pose, Side side) {
  return side == Side::Right ? pose.right : pose.left;
}

Vec2 angles(const LegAngles& leg) {
  return {leg.theta, leg.zeta};
}
LegAngles leg_from(const Vec2& q) {
  return {q[0], q[1]};
}

Vec2 lerp(const Vec2& a, const Vec2& b, double u) {
  return a + u * (b - a);
}

// Arms follow the legs (phase 3); simpler figures keep them at zero.
void swing_arms(const WalkSpec& spec, PoseAngles& pose) {
  if (!traits(spec.figure).arms) return;
  pose.arm_right = arm_for_leg(spec.params, pose.right.theta);
  pose.arm_left = arm_for_leg(spec.params, pose.left.theta);
}

// Appends one frame of `state` with the cursor's pose; IK diagnostics are in sagittal
// coordinates relative to the step origin and moved to the world here.
void emit(const State& state, WalkContext& ctx, const WalkCursor& cursor, int i, int n, IkReport ik,
          const char* equation, bool planted_swing, bool planted_stance, double alpha = kPi / 2,
          double beta = 0.0) {
  const WalkSpec& spec = ctx.spec;
  Frame f;
  f.index = static_cast<int>(ctx.timeline.frames.size());
  f.step = state.step;
  f.swing = state.swing;
  f.state = state.kind;
  f.frame_in_state = i;
  f.frames_in_state = n + 1;
  f.t = i * spec.params.dt;
  f.time = f.index * spec.params.dt;
  f.alpha = alpha;
  f.beta = beta;
  f.pose = cursor.pose;
  swing_arms(spec, f.pose);
  f.joints = pose_joints(spec.figure, spec.params, f.pose);
  const bool swing_right = state.swing == Side::Right;
  f.planted_right = swing_right ? planted_swing : planted_stance;
  f.planted_left = swing_right ? planted_stance : planted_swing;
  ik.target += cursor.origin;
  ik.reached += cursor.origin;
  f.ik = ik;
  f.equation = equation;
  ctx.timeline.frames.push_back(f);
}

void close_span(const State& state, WalkContext& ctx, int first, double drift) {
  StateSpan span;
  span.step = state.step;
  span.swing = state.swing;
  span.state = state.kind;
  span.first = first;
  span.last = static_cast<int>(ctx.timeline.frames.size()) - 1;
  span.drift = drift;
  // The largest joint jump into this state: 0 wherever a state starts from the pose the
  // last one ended in; seed mode's drift shows here where it hands over to the rest pose.
  if (first > 0) {
    const Frame& before = ctx.timeline.frames[static_cast<size_t>(first - 1)];
    const Frame& after = ctx.timeline.frames[static_cast<size_t>(first)];
    for (int j = 0; j < kJointCount; ++j) {
      const auto k = static_cast<size_t>(j);
      span.seam = std::max(span.seam, (after.joints[k] - before.joints[k]).norm());
    }
  }
  ctx.timeline.spans.push_back(span);
  ctx.timeline.max_drift = std::max(ctx.timeline.max_drift, drift);
}

// One IK frame of the seed's scheme or the exact one, for any of the chains.
template <class Chain>
Vec2 solve_frame(const WalkContext& ctx, const Chain& chain, const Vec2& q, const Vec2& target,
                 const Vec2& seed_increment, IkReport& report) {
  if (ctx.spec.ik == IkMode::Exact) return ik_solve(chain, q, target, ctx.ik, &report);
  report = IkReport{};
  report.iterations = 1;
  const Vec2 next = ik_step(chain, q, seed_increment, ctx.ik, &report);
  describe(chain, next, target, report);
  return next;
}

// ---- State 1: rest (Fig. 1) ---------------------------------------------------------------
void run_rest(const State& state, WalkContext& ctx, WalkCursor& cursor) {
  const int first = static_cast<int>(ctx.timeline.frames.size());
  cursor.pose = rest_pose(ctx.spec.params, ctx.spec.figure, cursor.origin);
  IkReport ik;
  describe(LiftChain{ctx.spec.params.L}, Vec2::Zero(), lift_start(), ik);
  emit(state, ctx, cursor, 0, 0, ik, "Fig. 1", true, true);
  close_span(state, ctx, first, 0.0);
}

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

}  // namespace

PoseAngles rest_pose(const Params& p, FigureKind /*figure*/, const Vec2& origin) {
  PoseAngles pose;
  pose.hip = origin + Vec2(0.0, 2 * p.L);
  return pose;
}

void run_state(const State& state, WalkContext& ctx, WalkCursor& cursor) {
  switch (state.kind) {
    case StateKind::Rest:
      return run_rest(state, ctx, cursor);
    case StateKind::Lift:
      return run_lift(state, ctx, cursor);
    case StateKind::Step:
      return run_step(state, ctx, cursor);
    case StateKind::Pullup:
      return run_pullup(state, ctx, cursor);
  }
}

}  // namespace walk
