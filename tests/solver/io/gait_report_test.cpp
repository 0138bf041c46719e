// The gait report's numbers against values worked out by hand from the parameters.
//
// Frame counts (exact IK, phase 2+, DESIGN's rule that each state's first frame repeats
// the pose the last one ended in): a step is rest (1 frame) + lift, step and pull-up
// (N + 1 frames each), F = 1 + 3(N + 1) frames, and the walk ends with one more rest
// frame: K·F + 1 frames, so the walk lasts K·F·dt from its first frame to its last.
//
// Joint ranges come from an independent model of the exact walk: every leg is a two-link
// chain of equal links L, so for a hip H and a foot F the knee-back solution is
//   ζ = 2 acos(|F − H| / 2L),   thigh's world angle φ = atan2(dx, −dy) + ζ/2,   θ = φ + pitch
// with the hip, foot and pitch of each state taken from the seed's equations:
//   lift:    H = (0, 2L), pitch 0, swing foot on the line from (0, 0) to eq. (2)'s point;
//   step:    H = 2L(cos α, sin α), pitch 90° − α, α = c₂t² + c₁t + c₀ (eq. 8), swing foot on
//            the line from eq. (2) to (s, 0), stance leg straight (θ = 0);
//   pull-up: H on the line from eq. (11) to eq. (12), pitch (90° − α₁)(1 − u), swing foot at
//            (s, 0), trailing foot at (u·s, clearance·sin πu) — the arc DESIGN's phase-2
//            rule gives it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "solver/io/gait_report.h"
#include "solver/model/state_machine.h"

namespace walk {
namespace {

WalkSpec spec_of(FigureKind figure, int steps) {
  WalkSpec spec;
  spec.figure = figure;
  spec.params = default_params(figure);
  spec.steps = steps;
  return spec;
}

// Hand-built walks, so that a test can count the right answer itself: add_frame appends a
// frame that starts as a copy of the last one (the first: every joint at the origin, both
// feet planted) and extends the state's span, or opens a new one.
Frame& add_frame(Timeline& tl, StateKind state, Side swing) {
  Frame frame;
  if (tl.frames.empty()) {
    frame.joints.fill(Vec3::Zero());
  } else {
    frame = tl.frames.back();
  }
  frame.index = static_cast<int>(tl.frames.size());
  frame.state = state;
  frame.swing = swing;
  // frame_in_state and frames_in_state keep their defaults (0 of 1): the report must find
  // a state's last frame from the spans.
  const bool same_state =
      !tl.spans.empty() && tl.spans.back().state == state && tl.spans.back().swing == swing;
  if (same_state) {
    tl.spans.back().last = frame.index;
  } else {
    tl.spans.push_back({0, swing, state, frame.index, frame.index, 0.0, 0.0});
  }
  tl.frames.push_back(frame);
  return tl.frames.back();
}

LegAngles& leg_of(Frame& f, Side side) {
  return side == Side::Right ? f.pose.right : f.pose.left;
}
Vec3& joint_of(Frame& f, Joint joint) {
  return f.joints[static_cast<size_t>(joint)];
}

struct Ranges {
  double hip_lo = 0, hip_hi = 0, thigh_lo = 0, thigh_hi = 0, knee_hi = 0, knee_swing = 0;
};

// The oracle: θ and ζ of both legs over one step, by the law of cosines.
Ranges oracle_ranges(const Params& p) {
  Ranges r;
  const double L = p.L;
  auto leg = [&](const Vec2& hip, const Vec2& foot, double pitch, bool swing_phase) {
    const Vec2 d = foot - hip;
    const double zeta = 2 * std::acos(std::min(1.0, d.norm() / (2 * L)));
    const double theta = std::atan2(d.x(), -d.y()) + zeta / 2 + pitch;
    r.hip_lo = std::min(r.hip_lo, theta);
    r.hip_hi = std::max(r.hip_hi, theta);
    r.thigh_lo = std::min(r.thigh_lo, theta - pitch);
    r.thigh_hi = std::max(r.thigh_hi, theta - pitch);
    r.knee_hi = std::max(r.knee_hi, zeta);
    if (swing_phase) r.knee_swing = std::max(r.knee_swing, zeta);
  };
  const Vec2 lift_end(L * std::sin(p.theta1), L - L * std::cos(p.theta1));  // eq. (2)
  const Vec2 planted(p.s, 0.0);                                             // eq. (7)
  auto alpha = [&](int i) {
    const double t = i * p.dt;
    return p.c2 * t * t + p.c1 * t + p.c0;  // eq. (8)
  };
  const double alpha1 = alpha(p.N);
  const Vec2 hip3 = 2 * L * Vec2(std::cos(alpha1), std::sin(alpha1));  // eq. (11)
  const Vec2 hip4(p.s, 2 * L);                                         // eq. (12)
  for (int i = 0; i <= p.N; ++i) {
    // Every path is the seed's line, eased: smoothstep v(i/N) for the lift and the pull-up.
    const double x = static_cast<double>(i) / p.N, u = x * x * (3 - 2 * x);
    leg({0, 2 * L}, u * lift_end, 0.0, true);
    const double a = alpha(i);
    const double w = x * x * (2 - x);  // the step's foot eases in (w(u) = u²(2 − u))
    leg(2 * L * Vec2(std::cos(a), std::sin(a)), lift_end + w * (planted - lift_end), kPi / 2 - a,
        true);
    const Vec2 hip = hip3 + u * (hip4 - hip3);
    const double pitch = (kPi / 2 - alpha1) * (1 - u);
    leg(hip, planted, pitch, false);
    leg(hip, Vec2(u * p.s, p.clearance * std::pow(std::sin(kPi * u), 2)), pitch,
        true);  // trailing, swings
  }
  return r;
}

}  // namespace

TEST_CASE("gait report of monster2: times, lengths and speeds from the frame count", "[gait]") {
  WalkSpec spec = spec_of(FigureKind::Monster2, 3);
  spec.params.N = 24;  // even, so that the pull-up's middle frame is u = 1/2
  const Params& p = spec.params;
  const Timeline tl = solve_walk(spec);
  const GaitReport r = measure_gait(tl);
  // A step is a rest (one frame) and three states of N frames each (i = 1 … N; a state's
  // i = 0 is the previous state's last frame): 73 frames, and the walk's closing rest.
  const int K = 3, F = 1 + 3 * p.N;
  REQUIRE(tl.frames.size() == static_cast<size_t>(K * F + 1));
  // Defaults: dt = 0.02 s, so a step lasts 73 · 0.02 = 1.46 s: 41.10 steps/min.
  REQUIRE(r.duration == Approx(K * F * p.dt));
  REQUIRE(r.step_time == Approx(F * p.dt));
  REQUIRE(r.cadence == Approx(60.0 / (F * p.dt)));
  REQUIRE(r.cadence == Approx(41.0959).epsilon(1e-4));
  // Each step the hips advance s = 0.5 m: 0.5 / 1.46 = 0.3425 m/s; a cycle is two steps.
  REQUIRE(r.step_length == Approx(p.s).epsilon(1e-9));
  REQUIRE(r.stride_length == Approx(2 * p.s).epsilon(1e-9));
  REQUIRE(r.speed == Approx(p.s / (F * p.dt)).epsilon(1e-9));
  REQUIRE(r.froude == Approx(r.speed * r.speed / (p.gravity * 2 * p.L)));
  // Lift: the foot rises on a straight line to eq. (2)'s y₁ = L(1 − cos θ₁) = 0.1170 m;
  // the step then lowers it on a straight line, so y₁ is the swing's peak.
  REQUIRE(r.swing_foot_peak == Approx(p.L * (1 - std::cos(p.theta1))).epsilon(1e-9));
  // Pull-up: the trailing foot rides the arc h·sin²(πu) on the hip's eased clock; with N
  // even, frame N/2 is u = v(1/2) = 1/2, the arc's top: the peak is exactly h.
  REQUIRE(r.trailing_foot_peak == Approx(p.clearance).epsilon(1e-9));
  // Both feet are down at rest, at touch-down and at the pull-up's end, but only at those
  // instants: the swing foot lifts in the lift's first interval, the trailing foot in the
  // pull-up's, and every other interval with both feet planted is a hold. The seed's walk
  // has no double-support phase.
  REQUIRE(r.double_support == 0.0);
  // States: rest 1 frame, the others N, shares of the F frames of a step.
  REQUIRE(r.states[0].frames == Approx(1));
  for (size_t k = 1; k < 4; ++k) {
    REQUIRE(r.states[k].frames == Approx(p.N));
    REQUIRE(r.states[k].seconds == Approx(p.N * p.dt));
    REQUIRE(r.states[k].percent == Approx(100.0 * p.N / F));
  }
  REQUIRE_FALSE(r.arms);
}

TEST_CASE("gait report: hip and knee ranges equal the law-of-cosines model", "[gait]") {
  for (FigureKind figure : {FigureKind::Monster2, FigureKind::Snowman, FigureKind::Stick}) {
    WalkSpec spec = spec_of(figure, 2);
    Params& p = spec.params;
    // Away from the defaults, so nothing is tuned to them.
    p.theta1 = radians(33);
    p.N = 30;
    p.dt = 0.015;
    p.s *= 0.9;
    INFO(figure_name(figure));
    const Timeline tl = solve_walk(spec);
    const GaitReport r = measure_gait(tl);
    const Ranges o = oracle_ranges(p);
    REQUIRE(r.hip_min == Approx(o.hip_lo).margin(1e-6));
    REQUIRE(r.hip_max == Approx(o.hip_hi).margin(1e-6));
    REQUIRE(r.thigh_min == Approx(o.thigh_lo).margin(1e-6));
    REQUIRE(r.thigh_max == Approx(o.thigh_hi).margin(1e-6));
    // The stance leg leans back with the body at the fall's end: 90° − α₁ behind vertical.
    const double T = p.N * p.dt;
    REQUIRE(r.thigh_min <= -(kPi / 2 - (p.c2 * T * T + p.c1 * T + p.c0)) + 1e-9);
    REQUIRE(r.knee_min == Approx(0.0).margin(1e-9));
    REQUIRE(r.knee_max == Approx(o.knee_hi).margin(1e-6));
    REQUIRE(r.knee_swing_peak == Approx(o.knee_swing).margin(1e-6));
    // The lift's end alone has ζ = θ₁ (thigh at θ₁, shin vertical), so the peak is ≥ θ₁.
    REQUIRE(r.knee_swing_peak >= p.theta1 - 1e-9);
    REQUIRE(r.cadence == Approx(60.0 / ((1 + 3 * p.N) * p.dt)));
    if (traits(figure).arms) {
      // Each arm swings ±arm_swing about the vertical, its extremes at the widest stride
      // (arm_swing.h): the right arm back when the right leg leads, forward when it trails.
      REQUIRE(r.arms);
      REQUIRE(r.arm_min == Approx(-p.arm_swing).margin(1e-12));
      REQUIRE(r.arm_max == Approx(p.arm_swing).margin(1e-12));
    }
  }
}

TEST_CASE("gait report: the trailing leg's knee counts in the pull-up, a knee-less one not",
          "[gait]") {
  // One step, a frame a state: the swing leg bends 0.5 in the lift and 0.7 in the step; in
  // the pull-up the support (planted) leg bends 0.9, which is no swing, and the trailing
  // leg, swinging forward, 0.8. The phase-1 monster's trailing leg is a knee-less stick:
  // its 0.8 (a bend it cannot have, so that reading it would show) is no knee bend.
  struct Case {
    FigureKind figure;
    Side swing;
    double peak;
  };
  for (const Case c :
       {Case{FigureKind::Monster2, Side::Left, 0.8}, Case{FigureKind::Stick, Side::Right, 0.8},
        Case{FigureKind::Monster, Side::Right, 0.7}}) {
    INFO(figure_name(c.figure));
    Timeline tl;
    tl.spec = spec_of(c.figure, 1);
    const Side trailing = other(c.swing);
    add_frame(tl, StateKind::Rest, c.swing);
    leg_of(add_frame(tl, StateKind::Lift, c.swing), c.swing).zeta = 0.5;
    leg_of(add_frame(tl, StateKind::Step, c.swing), c.swing).zeta = 0.7;
    Frame& pullup = add_frame(tl, StateKind::Pullup, c.swing);
    leg_of(pullup, c.swing).zeta = 0.9;
    leg_of(pullup, trailing).zeta = 0.8;
    CHECK(measure_gait(tl).knee_swing_peak == c.peak);
  }
}

TEST_CASE("gait report: double support is time with both feet planted, holds left out", "[gait]") {
  // Seven frames by hand. Frame 1 repeats frame 0's pose (to 1e-14 m: rounding, as a
  // state's first frame repeats the last one's), frame 6 repeats frame 5's: two holds.
  // Of the other four intervals, 1→2 has both feet planted at both ends (the hip moves
  // over them), 2→3 lifts the right foot, 3→4 swings it and 4→5 sets it down: 1 of 4.
  Timeline tl;
  tl.spec = spec_of(FigureKind::Monster2, 1);
  add_frame(tl, StateKind::Rest, Side::Right);
  joint_of(add_frame(tl, StateKind::Lift, Side::Right), Joint::Hip).x() += 1e-14;
  joint_of(add_frame(tl, StateKind::Lift, Side::Right), Joint::Hip).x() += 0.1;
  for (const double foot_x : {0.3, 0.6}) {
    Frame& swing = add_frame(tl, StateKind::Step, Side::Right);
    swing.planted_right = false;
    joint_of(swing, Joint::FootR) = Vec3(foot_x, 0.1, 0.0);
    joint_of(swing, Joint::Hip).x() += 0.1;
  }
  Frame& touch_down = add_frame(tl, StateKind::Step, Side::Right);
  touch_down.planted_right = true;
  joint_of(touch_down, Joint::FootR) = Vec3(0.6, 0.0, 0.0);
  add_frame(tl, StateKind::Rest, Side::Right);
  REQUIRE(tl.frames.size() == 7);
  const GaitReport r = measure_gait(tl);
  CHECK(r.double_support == 0.25);
  // The step's touch-down is its span's last frame: the right foot 0.6 m ahead of the left,
  // which stayed at x = 0 (the frames before it in the step are in the air).
  CHECK(r.step_length == Approx(0.6).epsilon(1e-12));
  // The report says what it counted.
  const std::string text = format_gait_report(tl, r);
  CHECK(text.find("25.0 %") != std::string::npos);
  CHECK(text.find("holds") != std::string::npos);
}

TEST_CASE("gait report of the phase-1 monster: a cycle is one right step", "[gait]") {
  const WalkSpec spec = spec_of(FigureKind::Monster, 2);
  const GaitReport r = measure_gait(solve_walk(spec));
  REQUIRE(r.step_length == Approx(spec.params.s).epsilon(1e-9));
  REQUIRE(r.stride_length == Approx(spec.params.s).epsilon(1e-9));
}

TEST_CASE("the gait report table names its sources and the normative ranges", "[gait]") {
  const Timeline tl = solve_walk(spec_of(FigureKind::Stick, 2));
  const std::string text = format_gait_report(tl, measure_gait(tl));
  for (const char* s : {"cadence", "100 … 120 steps/min", "walking speed", "1.2 … 1.4 m/s",
                        "−10 … +30°", "≈ 60°", "Perry & Burnfield", "Winter", "pullup (State 4)"}) {
    INFO(s);
    REQUIRE(text.find(s) != std::string::npos);
  }
}

}  // namespace walk
