// DESIGN's invariants of every timeline, as one checker the tests share, and the random
// parameter sets they are checked over.
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "solver/base/input_error.h"
#include "solver/model/pose.h"
#include "solver/model/shapes.h"
#include "solver/model/state_machine.h"
#include "solver/model/timeline.h"

namespace walk::testing {

inline bool finite(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

// The test's own smoothstep (docs/states.md: the lift and the pull-up are timed by
// v(u) = 3u² − 2u³, the step by w(u) = u²(2 − u)).
inline double eased(int i, int n) {
  const double u = std::min(1.0, static_cast<double>(i) / n);
  return u * u * (3 - 2 * u);
}

// Every angle of a pose, for frame-to-frame changes.
inline std::array<double, 9> pose_angles(const PoseAngles& p) {
  return {p.right.theta,     p.right.zeta,      p.left.theta,     p.left.zeta,     p.pitch,
          p.arm_right.swing, p.arm_right.elbow, p.arm_left.swing, p.arm_left.elbow};
}

// The largest change of any joint angle from frame g to frame f.
inline double angle_change(const Frame& g, const Frame& f) {
  const auto a = pose_angles(g.pose), b = pose_angles(f.pose);
  double change = 0.0;
  for (size_t k = 0; k < a.size(); ++k) change = std::max(change, std::abs(b[k] - a[k]));
  return change;
}

inline double joint_move(const Frame& g, const Frame& f) {
  double move = 0.0;
  for (size_t k = 0; k < f.joints.size(); ++k) {
    move = std::max(move, (f.joints[k] - g.joints[k]).norm());
  }
  return move;
}

// The invariants of docs/design.md, for every frame of a solved walk:
//  * every number finite; every joint at or above y = 0 and every shape above the drawn
//    ground; ζ in [0, ζmax];
//  * exact mode: every IK target met to 1e-9·L, the trailing foot (phase 2+) on its path
//    (u·s, clearance·sin²(πu)), the hips k·s ahead after step k;
//  * no planted foot slides; arms within ±arm_swing (≤ 60°) of the body's down axis and the
//    elbow in [0, 150°]; no frame repeats the previous one outside rest;
//  * the reported drift includes every jump into rest;
//  * natural gait (check_natural_invariants): no contact point slides, the hips move
//    forward every frame, the walk starts and stops standing, the trunk stays upright.
inline void check_natural_invariants(const Timeline& tl);
inline void check_invariants(const Timeline& tl) {
  const Params& p = tl.spec.params;
  const FigureTraits& t = traits(tl.spec.figure);
  const bool exact = tl.spec.ik == IkMode::Exact;
  const double tol = 1e-9 * p.L;
  REQUIRE(!tl.frames.empty());
  REQUIRE(std::isfinite(tl.max_drift));
  if (exact) REQUIRE(tl.max_drift <= 1e-9);
  double origin_x = 0.0;  // the step's stance foot
  int rests = 0;
  for (size_t i = 0; i < tl.frames.size(); ++i) {
    const Frame& f = tl.frames[i];
    INFO("frame " << f.index << ": " << state_name(f.state) << " of step " << f.step
                  << ", i = " << f.frame_in_state << " of " << f.frames_in_state);
    REQUIRE(f.index == static_cast<int>(i));
    for (const Vec3& j : f.joints) {
      REQUIRE(finite(j));
      REQUIRE(j.y() >= -tol);
    }
    for (double a : pose_angles(f.pose)) REQUIRE(std::isfinite(a));
    REQUIRE(std::isfinite(f.alpha));
    REQUIRE(std::isfinite(f.ik.residual));
    const Shapes shapes = make_shapes(tl.spec.figure, p, f);
    for (const Sphere& s : shapes.spheres) {
      REQUIRE(s.center.y() - s.radius >= shapes.ground.height - tol);
    }
    for (const Capsule& c : shapes.capsules) {
      REQUIRE(std::min(c.a.y(), c.b.y()) - c.radius >= shapes.ground.height - tol);
    }
    for (const LegAngles& leg : {f.pose.right, f.pose.left}) {
      REQUIRE(leg.zeta >= 0.0);
      REQUIRE(leg.zeta <= p.zeta_max + 1e-12);
    }
    if (t.arms) {
      for (const ArmAngles& arm : {f.pose.arm_right, f.pose.arm_left}) {
        REQUIRE(std::abs(arm.swing) <= p.arm_swing + 1e-12);
        REQUIRE(std::abs(arm.swing) <= radians(90));
        REQUIRE(arm.elbow >= 0.0);
        REQUIRE(arm.elbow <= radians(150) + 1e-12);
      }
    }
    const bool moving = f.state != StateKind::Rest;
    if (exact && moving) REQUIRE(f.ik.residual <= tol);
    if (f.state == StateKind::Rest && tl.spec.gait == Gait::Seed) {
      // The k-th rest stands at the step's origin: the hips k·s ahead in exact mode, and
      // ahead of the last rest in seed mode.
      const double x = at(f.joints, Joint::Hip).x();
      if (exact) REQUIRE(std::abs(x - rests * p.s) <= 1e-8 * p.L);
      if (rests > 0 && x != origin_x) REQUIRE(x > origin_x);
      origin_x = x;
      ++rests;
    }
    if (exact && f.state == StateKind::Pullup && t.left_knee && f.frame_in_state <= p.N) {
      // The trailing foot's path, from the step's stance spot to beside the planted foot.
      const double u = eased(f.frame_in_state, p.N);
      const Vec3 foot = at(f.joints, f.swing == Side::Right ? Joint::FootL : Joint::FootR);
      REQUIRE(std::abs(foot.x() - (origin_x + u * p.s)) <= 1e-8 * p.L);
      REQUIRE(std::abs(foot.y() - p.clearance * std::pow(std::sin(kPi * u), 2)) <= 1e-8 * p.L);
    }
    if (i == 0 || tl.spec.gait == Gait::Natural) continue;
    const Frame& g = tl.frames[i - 1];
    if (f.planted_right && g.planted_right) {
      REQUIRE((at(f.joints, Joint::FootR) - at(g.joints, Joint::FootR)).norm() <= tol);
    }
    if (f.planted_left && g.planted_left) {
      REQUIRE((at(f.joints, Joint::FootL) - at(g.joints, Joint::FootL)).norm() <= tol);
    }
    // Only rest holds a pose; every other frame moves.
    if (moving) REQUIRE(joint_move(g, f) > 1e-12 * p.L);
    // Seed mode's jump into the rest pose is part of its drift.
    if (!moving) REQUIRE(joint_move(g, f) <= tl.max_drift * p.L + tol);
  }
  // The spans cover the frames in order.
  int next = 0;
  for (const StateSpan& span : tl.spans) {
    REQUIRE(span.first == next);
    REQUIRE(span.last >= span.first);
    REQUIRE(span.drift <= tl.max_drift);
    next = span.last + 1;
  }
  REQUIRE(next == static_cast<int>(tl.frames.size()));
  if (tl.spec.gait == Gait::Natural) check_natural_invariants(tl);
}

// The points of a foot that touch the ground in a contact: the heel in the heel rocker, the
// toe in the toe rocker, both when flat.
inline std::vector<Joint> contact_points(Contact contact, Side side) {
  const bool r = side == Side::Right;
  switch (contact) {
    case Contact::Heel:
      return {r ? Joint::HeelR : Joint::HeelL};
    case Contact::Toe:
      return {r ? Joint::ToeR : Joint::ToeL};
    case Contact::Flat:
      return {r ? Joint::HeelR : Joint::HeelL, r ? Joint::ToeR : Joint::ToeL};
    case Contact::Swing:
      break;
  }
  return {};
}

inline void check_natural_invariants(const Timeline& tl) {
  const Params& p = tl.spec.params;
  const double tol = 1e-9 * p.L;
  const Frame& first = tl.frames.front();
  const Frame& last = tl.frames.back();
  // Starts and stops standing: both feet flat, side by side, under the hips.
  for (const Frame* f : {&first, &last}) {
    INFO("frame " << f->index);
    REQUIRE(f->state == StateKind::Rest);
    REQUIRE(f->contact_right == Contact::Flat);
    REQUIRE(f->contact_left == Contact::Flat);
    REQUIRE(std::abs(at(f->joints, Joint::FootR).x() - at(f->joints, Joint::Hip).x()) <= tol);
    REQUIRE(std::abs(at(f->joints, Joint::FootL).x() - at(f->joints, Joint::Hip).x()) <= tol);
  }
  for (size_t i = 0; i < tl.frames.size(); ++i) {
    const Frame& f = tl.frames[i];
    INFO("natural frame " << f.index << ": " << state_name(f.state) << " of step " << f.step);
    REQUIRE(std::abs(f.pose.pitch) <= radians(5));  // an upright trunk
    REQUIRE(f.planted_right == (f.contact_right != Contact::Swing));
    REQUIRE(f.planted_left == (f.contact_left != Contact::Swing));
    // Never both feet in the air (walking, not running), and double support is both down.
    REQUIRE((f.planted_right || f.planted_left));
    if (f.state == StateKind::Double) REQUIRE((f.planted_right && f.planted_left));
    if (f.state == StateKind::Single) REQUIRE(f.planted_right != f.planted_left);
    // Every foot joint is the figure's own: the ankle at the leg's tip, the heel and toe on
    // the foot's sole.
    for (Side side : {Side::Right, Side::Left}) {
      const bool r = side == Side::Right;
      const Contact c = r ? f.contact_right : f.contact_left;
      for (Joint j : contact_points(c, side)) REQUIRE(std::abs(at(f.joints, j).y()) <= tol);
    }
    if (i == 0) continue;
    const Frame& g = tl.frames[i - 1];
    // The hips move forward every frame once walking has started.
    REQUIRE(at(f.joints, Joint::Hip).x() > at(g.joints, Joint::Hip).x());
    // No contact point slides: a point on the ground in both frames stays put.
    for (Side side : {Side::Right, Side::Left}) {
      const bool r = side == Side::Right;
      const auto now = contact_points(r ? f.contact_right : f.contact_left, side);
      const auto before = contact_points(r ? g.contact_right : g.contact_left, side);
      for (Joint j : now) {
        if (std::find(before.begin(), before.end(), j) == before.end()) continue;
        REQUIRE((at(f.joints, j) - at(g.joints, j)).norm() <= tol);
      }
    }
  }
}

// The seams: the largest per-frame joint-angle change at a state's first or last frame,
// as a multiple of the largest inside that state or its neighbour on that side (a rest
// between two states is a hold: its neighbours are the moving states around it). States
// with fewer than 4 frames, and walks with N < 4 (whose paths have no inside frame: the
// phase-1 pull-up's hip would jump in N frames beside its dragged stick's many), have no
// inside to compare with and are skipped. Returns the worst ratio: at most 2 at every
// figure's defaults, at most kSeamRatioBound anywhere in exact mode.
// The bound of worst_seam_ratio over every walk exact mode solves. A step lands at the
// line's mean speed (its ease-in, w(u) = u²(2 − u), ends with w' = 1) onto a knee that may
// be all but straight, and near full reach the knee bends like √(distance from full
// reach), so like √(1 − u) over the step's last frames: with frames evenly timed the last
// changes the knee by √1 − √0 = 1 where the one before changed it by √2 − √1, a ratio of
// 1/(√2 − 1) = 1 + √2 ≈ 2.414 whatever N, and less the further from full reach the foot
// lands. (The random runs found 2.09–2.21 for monster walks landing at 3° of knee bend
// with N = 4 to 18; a target met only in a state's last frame jumps far more.)
inline constexpr double kSeamRatioBound = 2.414213562373095;  // 1 + √2

inline double worst_seam_ratio(const Timeline& tl) {
  if (tl.spec.params.N < 4) return 0.0;
  struct Moving {
    std::vector<double> changes;  // change into each of the state's frames
    double inside() const {
      double m = 0.0;
      for (size_t k = 1; k + 1 < changes.size(); ++k) m = std::max(m, changes[k]);
      return m;
    }
  };
  std::vector<Moving> states;
  for (const StateSpan& span : tl.spans) {
    if (span.state == StateKind::Rest) continue;
    Moving m;
    for (int k = span.first; k <= span.last; ++k) {
      const auto i = static_cast<size_t>(k);
      m.changes.push_back(i == 0 ? 0.0 : angle_change(tl.frames[i - 1], tl.frames[i]));
    }
    states.push_back(m);
  }
  double worst = 0.0;
  for (size_t s = 0; s < states.size(); ++s) {
    const Moving& m = states[s];
    if (m.changes.size() < 4) continue;
    const double before = s > 0 ? states[s - 1].inside() : 0.0;
    const double after = s + 1 < states.size() ? states[s + 1].inside() : 0.0;
    const double first_limit = std::max(m.inside(), before);
    const double last_limit = std::max(m.inside(), after);
    if (first_limit > 0) worst = std::max(worst, m.changes.front() / first_limit);
    if (last_limit > 0) worst = std::max(worst, m.changes.back() / last_limit);
  }
  return worst;
}

// The walk-solve arguments that solve `spec` again: its figure, steps, modes and every
// parameter, each in its written unit to 17 significant digits (exact for a double).
inline std::string solve_arguments(const WalkSpec& spec) {
  std::ostringstream out;
  out.precision(17);
  out << "--figure " << figure_name(spec.figure) << " --steps " << spec.steps << " --ik "
      << ik_mode_name(spec.ik) << " --fall " << fall_model_name(spec.fall);
  if (spec.gait == Gait::Natural) out << " --gait natural";
  for (const ParamSpec& p : param_specs())
    out << " --set " << p.name << "=" << written_value(p, spec.params);
  return out.str();
}

// One value of `spec`'s documented range: one draw in 20 uniform over the whole range (so
// that over 1000 sets each parameter reaches its edges ~50 times), the rest spread around
// `preferred` (so that enough walks are valid to check); open ends are never drawn.
inline double draw_in_range(std::mt19937& rng, const ParamSpec& spec, double preferred) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const double lo = spec.lo, hi = spec.hi;
  double v = preferred;
  if (lo == hi) return lo;
  if (U(rng) < 0.05) {
    v = lo + (hi - lo) * U(rng);
  } else if (preferred == 0.0) {
    v = lo + (hi - lo) * 0.02 * U(rng);
  } else {
    v = preferred * std::exp(0.6 * (2 * U(rng) - 1));  // ×/÷ 1.8
  }
  v = std::clamp(v, lo, hi);
  const double nudge = 1e-9 * std::max(1.0, std::abs(hi - lo));
  if (spec.lo_open && v <= lo) v = lo + nudge;
  if (spec.hi_open && v >= hi) v = hi - nudge;
  if (spec.integer) v = std::clamp(std::round(v), std::ceil(lo), std::floor(hi));
  return v;
}

// Every parameter drawn in its documented range (written units). The draws that are not
// uniform over the whole range centre on the figure's defaults made coherent with what was
// drawn before: lengths scale with the drawn L, the fall's c1 and c2 share a drop of 1–40°
// over the step's N·dt, so that enough walks are valid to check. N goes up to max_N
// (log-uniform; the larger run, scripts/random-walks.sh, goes up to the range's 10000).
inline Params draw_params(std::mt19937& rng, FigureKind figure, int max_N = 200) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const Params defaults = default_params(figure);
  Params p = defaults;
  auto draw = [&](const char* name, double preferred) {
    const ParamSpec& spec = *find_param(name);
    const double v = draw_in_range(rng, spec, preferred);
    spec.set(p, spec.angle ? radians(v) : v);
  };
  draw("L", defaults.L);
  const double scale = p.L / defaults.L;
  p.N = static_cast<int>(std::round(std::exp(std::log(static_cast<double>(max_N)) * U(rng))));
  draw("dt", defaults.dt);
  const double T = p.N * p.dt;
  const double drop = 1 + 39 * U(rng), share = U(rng);  // degrees
  for (const ParamSpec& spec : param_specs()) {
    const std::string name = spec.name;
    if (name == "L" || name == "N" || name == "dt") continue;
    double preferred = written_value(spec, defaults);
    if (name == "c1") preferred = -share * drop / T;
    if (name == "c2") preferred = -(1 - share) * drop / (T * T);
    if (*spec.unit == 'm' && spec.unit[1] == '\0') preferred *= scale;  // lengths
    // The natural gait's speed: 0 (take it from froude) half the time, else anywhere.
    if (name == "speed") {
      p.speed = U(rng) < 0.5 ? 0.0 : spec.hi * U(rng);
      continue;
    }
    draw(spec.name, preferred);
  }
  return p;
}

// A random walk that solves (solve_walk accepts it), every parameter drawn as above.
inline WalkSpec random_spec(std::mt19937& rng, FigureKind figure, IkMode ik, FallModel fall) {
  std::uniform_int_distribution<int> steps(1, 4);
  for (int attempt = 0; attempt < 100000; ++attempt) {
    WalkSpec spec;
    spec.figure = figure;
    spec.ik = ik;
    spec.fall = fall;
    spec.params = draw_params(rng, figure);
    spec.steps = steps(rng);
    try {
      solve_walk(spec);
      return spec;
    } catch (const InputError&) {
    }
  }
  FAIL("no valid random parameter set found");
  return {};
}

}  // namespace walk::testing
