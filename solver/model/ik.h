// Inverse kinematics for the seed's two-link chains (any IkChain of ik_chain.h: the
// states' chains in state2_lift.h, state3_step.h, state4_pullup.h).
//
//   eq. (5)/(10)/(14):  (δθ, δζ)ᵀ = J⁺ (δx, δy)ᵀ        eq. (6):  θ ← θ + δθ, ζ ← ζ + δζ
//
// Two modes (docs/ik.md):
//  * seed:  one such step per frame with the paper's constant δx = (x₁ − x₀)/N — open loop,
//           so its drift from the targets grows with the state and shrinks like 1/N;
//  * exact: every frame's target is solved by repeating the step (Newton's method with the
//           pseudo-inverse) until the residual is below 1e-12·L.
//
// The knee only bends backward: after every step ζ is clamped to [0, ζmax]. At the
// straight knee (ζ = 0) the Jacobian is singular — the foot cannot move along the leg to
// first order, since the leg's length 2L cos(ζ/2) has zero slope there — and J⁺ alone
// would move the foot sideways and bend the knee forward. There the step takes the
// law-of-cosines knee-back solution instead (two_link_ik.h): the analytic branch choice.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/base/enum_names.h"
#include "solver/model/conventions.h"
#include "solver/model/ik_chain.h"
#include "solver/model/pseudo_inverse.h"
#include "solver/model/two_link_ik.h"

namespace walk {

enum class IkMode { Exact, Seed };
inline constexpr EnumTable<IkMode, 2> kIkModeNames{
    {{IkMode::Exact, "exact"}, {IkMode::Seed, "seed"}}};
const char* ik_mode_name(IkMode mode);
IkMode parse_ik_mode(const std::string& name);  // throws InputError

struct Params;

struct IkSettings {
  // The one conversion from a walk's parameters: the leg, the knee's range, the
  // pseudo-inverse's threshold and damping (the rest keeps its defaults).
  static IkSettings from(const Params& p);

  double L = 0.5;  // both links' length
  double zeta_max = radians(150);
  double sv_threshold = 1e-8;  // relative: σ < threshold·σ₀ counts as 0
  double damping = 0.0;        // > 0: damped least squares instead of the plain J⁺
  double tolerance = 1e-12;    // exact mode: residual below tolerance·L
  int max_iterations = 200;
};

// What the preview shows of the IK at a frame.
struct IkReport {
  Vec2 target = Vec2::Zero();   // where the chain's end should be this frame
  Vec2 reached = Vec2::Zero();  // where it is
  Mat2 J = Mat2::Zero();        // the Jacobian at the solution
  Vec2 sigma = Vec2::Zero();    // its singular values
  double condition = 0.0;       // σ₀/σ₁ (a large finite stand-in when singular, for files)
  double residual = 0.0;        // |reached − target|
  int iterations = 0;           // Jacobian steps taken this frame
  bool branch = false;          // the singular straight-knee branch choice was used
  bool limited = false;         // a joint limit clamped ζ
};

// Keeps ζ in the knee's range; says whether it had to.
inline bool clamp_knee(Vec2& q, double zeta_max) {
  const double clamped = std::clamp(q[1], 0.0, zeta_max);
  const bool changed = clamped != q[1];
  q[1] = clamped;
  return changed;
}

// One update of eqs. (5)–(6): the chain's end should move by dp from where q puts it.
template <IkChain Chain>
Vec2 ik_step(const Chain& chain, const Vec2& q, const Vec2& dp, const IkSettings& settings,
             IkReport* report = nullptr) {
  const Mat2 J = chain.jacobian(q);
  const NormalEigen eigen = normal_eigen(J);
  Vec2 next;
  if (is_rank_deficient(eigen, settings.sv_threshold) && q[1] <= 0.0) {
    // The straight knee: take the knee-back solution for the point J⁺ could not reach.
    next = knee_back_ik(chain, settings.L, settings.L, chain.position(q) + dp);
    if (report) report->branch = true;
  } else {
    next = q + apply_pseudo_inverse(J, eigen, dp, settings.sv_threshold, settings.damping);
  }
  const bool limited = clamp_knee(next, settings.zeta_max);
  if (report) report->limited = report->limited || limited;
  return next;
}

// Fills the diagnostics of a solved frame.
template <IkChain Chain>
void describe(const Chain& chain, const Vec2& q, const Vec2& target, IkReport& report) {
  report.target = target;
  report.reached = chain.position(q);
  report.J = chain.jacobian(q);
  const Svd2 svd = svd2(report.J);
  report.sigma = svd.sigma;
  report.condition = std::min(condition_number(svd), 1e300);
  report.residual = (report.reached - report.target).norm();
}

// exact mode: Newton's method with the pseudo-inverse, from q0 (the previous frame), until
// the residual is below tolerance·L. A step that makes the residual worse is halved.
// With damping, λ shrinks with the residual (Levenberg–Marquardt style): damped far from
// the target, plain Newton near it, so exact mode still converges at the straight knee.
template <IkChain Chain>
Vec2 ik_solve(const Chain& chain, const Vec2& q0, const Vec2& target, const IkSettings& settings,
              IkReport* report = nullptr) {
  IkReport local;
  IkReport& r = report ? *report : local;
  r = IkReport{};
  Vec2 q = q0;
  clamp_knee(q, settings.zeta_max);
  double error = (target - chain.position(q)).norm();
  const double goal = settings.tolerance * settings.L;
  while (error > goal && r.iterations < settings.max_iterations) {
    ++r.iterations;
    Vec2 dp = target - chain.position(q);
    IkSettings step_settings = settings;
    step_settings.damping = std::min(settings.damping, error);
    Vec2 next = ik_step(chain, q, dp, step_settings, &r);
    double next_error = (target - chain.position(next)).norm();
    for (int halving = 0; halving < 30 && next_error > error; ++halving) {
      dp *= 0.5;
      next = ik_step(chain, q, dp, step_settings, &r);
      next_error = (target - chain.position(next)).norm();
    }
    if (next_error >= error) break;  // no progress possible (a joint limit or out of reach)
    q = next;
    error = next_error;
  }
  // Near the straight knee the end position pins ζ only to second order (the leg's length
  // is 2L cos(ζ/2)), so Newton leaves ζ ~ √tolerance; the closed form settles it there.
  // It also finishes where Newton stalls short of a reachable target: a large sv_threshold
  // drops the near-singular direction from J⁺, and the step can no longer move along it.
  if (q[1] < 1e-4 || error > goal) {
    const Vec2 closed = knee_back_ik(chain, settings.L, settings.L, target);
    const double closed_error = (target - chain.position(closed)).norm();
    if (closed[1] <= settings.zeta_max && closed_error <= std::max(error, goal)) {
      r.branch = r.branch || error > goal;
      q = closed;
    }
  }
  describe(chain, q, target, r);
  return q;
}

}  // namespace walk
