#include "solver/io/gait_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <vector>

#include "solver/base/text_table.h"

namespace walk {

namespace {

const Vec3& foot(const Frame& f, Side side) {
  return at(f.joints, side == Side::Right ? Joint::FootR : Joint::FootL);
}
const LegAngles& leg(const Frame& f, Side side) {
  return side == Side::Right ? f.pose.right : f.pose.left;
}

bool has_knee(const FigureTraits& figure, Side side) {
  return side == Side::Right || figure.left_knee;
}

bool both_planted(const Frame& f) {
  return f.planted_right && f.planted_left;
}

// A hold: the frame repeats the previous frame's pose, every joint to within `tolerance`
// (a state's first frame repeats the last one's pose up to rounding, ~1e-15 m).
bool is_hold(const Frame& f, const Frame& previous, double tolerance) {
  for (size_t k = 0; k < f.joints.size(); ++k) {
    if ((f.joints[k] - previous.joints[k]).norm() > tolerance) return false;
  }
  return true;
}

// Running minimum and maximum.
struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

}  // namespace

GaitReport measure_gait(const Timeline& tl) {
  GaitReport r;
  const Params& p = tl.spec.params;
  r.steps = tl.spec.steps;
  if (tl.frames.empty()) return r;
  const Frame& first = tl.frames.front();
  const Frame& last = tl.frames.back();
  r.duration = (last.index - first.index) * p.dt;
  r.step_time = r.duration / r.steps;
  r.cadence = 60.0 / r.step_time;
  const double advance = at(last.joints, Joint::Hip).x() - at(first.joints, Joint::Hip).x();
  r.speed = advance / r.duration;
  // A gait cycle is one step of each leg; the phase-1 monster steps with the right only.
  const FigureTraits& figure = traits(tl.spec.figure);
  r.stride_length = advance / r.steps * (figure.alternates ? 2 : 1);
  r.froude = r.speed * r.speed / (p.gravity * 2 * p.L);

  Range hip, thigh, knee, knee_swing, swing_foot, trailing_foot, arm;
  for (const Frame& f : tl.frames) {
    for (Side side : {Side::Right, Side::Left}) {
      hip.add(leg(f, side).theta);
      thigh.add(leg(f, side).theta - f.pose.pitch);
      knee.add(leg(f, side).zeta);
    }
    if (f.state == StateKind::Lift || f.state == StateKind::Step) {
      knee_swing.add(leg(f, f.swing).zeta);
      swing_foot.add(foot(f, f.swing).y());
    }
    if (f.state == StateKind::Pullup) {
      // The trailing leg swings forward too; the phase-1 monster's is a knee-less stick.
      const Side trailing = other(f.swing);
      trailing_foot.add(foot(f, trailing).y());
      if (has_knee(figure, trailing)) knee_swing.add(leg(f, trailing).zeta);
    }
    if (figure.arms) {
      arm.add(f.pose.arm_right.swing);
      arm.add(f.pose.arm_left.swing);
    }
  }
  // Touch-down is each step state's last frame: the swing foot lands ahead of the stance
  // foot. The spans say which frame that is (span indices count from the first frame).
  double step_lengths = 0.0;
  for (const StateSpan& span : tl.spans) {
    if (span.state != StateKind::Step) continue;
    const Frame& touch_down = tl.frames.at(static_cast<size_t>(span.last - first.index));
    step_lengths +=
        foot(touch_down, touch_down.swing).x() - foot(touch_down, other(touch_down.swing)).x();
  }
  // Double support as time: the share of frame-to-frame intervals (dt each) with both feet
  // planted at both ends (a planted foot does not slide, so they are down throughout). A
  // hold is no time spent walking and counts in neither. "Equal" is to the exact IK's
  // precision, 1e-9 L; a frame of motion moves the joints by about L/N.
  const double hold_tolerance = 1e-9 * p.L;
  int intervals = 0, both_planted_intervals = 0;
  for (size_t i = 1; i < tl.frames.size(); ++i) {
    const Frame& previous = tl.frames[i - 1];
    const Frame& f = tl.frames[i];
    if (is_hold(f, previous, hold_tolerance)) continue;
    ++intervals;
    if (both_planted(previous) && both_planted(f)) ++both_planted_intervals;
  }
  r.step_length = step_lengths / r.steps;
  r.hip_min = hip.lo;
  r.hip_max = hip.hi;
  r.thigh_min = thigh.lo;
  r.thigh_max = thigh.hi;
  r.knee_min = knee.lo;
  r.knee_max = knee.hi;
  r.knee_swing_peak = knee_swing.hi;
  r.swing_foot_peak = swing_foot.hi;
  r.trailing_foot_peak = trailing_foot.hi;
  r.double_support = intervals > 0 ? static_cast<double>(both_planted_intervals) / intervals : 0.0;
  r.arms = figure.arms;
  if (r.arms) {
    r.arm_min = arm.lo;
    r.arm_max = arm.hi;
  }

  // Durations: the steps' own spans (the walk's closing rest is not part of a step).
  std::array<double, kSeedStates.size()> frames{};
  for (const StateSpan& span : tl.spans) {
    if (&span == &tl.spans.back() && span.state == StateKind::Rest) continue;
    frames[static_cast<size_t>(span.state)] += span.last - span.first + 1;
  }
  double per_step = 0.0;
  for (double& f : frames) {
    f /= r.steps;
    per_step += f;
  }
  for (size_t k = 0; k < frames.size(); ++k) {
    r.states[k] = {frames[k], frames[k] * p.dt, 100.0 * frames[k] / per_step};
  }
  return r;
}

namespace {

// Normative values of healthy adults walking at their preferred speed, from
//  [P] J. Perry, J. M. Burnfield, Gait Analysis: Normal and Pathological Function,
//      2nd ed., SLACK, 2010 (ch. 1, 4, 5, 6: cadence ≈ 113 steps/min, 1.37 m/s, stride 1.41 m;
//      hip 30° flexion to 10° extension; knee ≈ 60° peak in swing, ≈ 15–20° in loading
//      response; stance 60 % / swing 40 % of the cycle, double support ≈ 20 %);
//  [W] D. A. Winter, Biomechanics and Motor Control of Human Movement, 4th ed., Wiley, 2009
//      (cadence ≈ 105–115 steps/min, natural speed ≈ 1.3–1.4 m/s);
//  [W92] D. A. Winter, "Foot trajectory in human gait: a precise and multifactorial motor
//      control task", Physical Therapy 72(1):45–53, 1992 (minimum toe clearance ≈ 1.3 cm);
//  [A] R. McN. Alexander, "Walking made simple", Science 308:58–59, 2005 (people walk at
//      Froude numbers around 0.25 and change to running near 0.5).
// Ranges are rounded to what a class remembers.
struct Row {
  std::string quantity, model, adult, note;
};

std::string deg_range(double lo, double hi) {
  return fmt::format("{:+.1f}", degrees(lo)) + " … " + fmt::format("{:+.1f}", degrees(hi)) + "°";
}

// The seed's states in a step's order, by their words: "rest + lift + step + pull-up".
std::string seed_states_joined(const std::string& separator) {
  std::string text;
  for (const StateInfo& row : kSeedStates) text += (text.empty() ? "" : separator) + row.word;
  return text;
}

// "Lift, step and pull-up have N frames each (…); rest is one frame, a hold.", from the
// rows (the moving states, then the holds), wrapped as the report's notes are.
std::string frame_counts_text() {
  std::vector<std::string> moving, holds;
  for (const StateInfo& row : kSeedStates) (row.hold ? holds : moving).emplace_back(row.word);
  auto listed = [](const std::vector<std::string>& words) {
    std::string text;
    for (size_t k = 0; k < words.size(); ++k) {
      text += (k == 0 ? "" : k + 1 == words.size() ? " and " : ", ") + words[k];
    }
    return text;
  };
  std::string text = listed(moving);
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text +
         " have N frames each (i = 1 … N; a state's i = 0 is the\n"
         "  previous state's last frame); " +
         listed(holds) + (holds.size() == 1 ? " is" : " are") + " one frame, a hold.";
}

std::string table(const std::vector<Row>& rows) {
  std::vector<std::vector<std::string>> cells;
  for (const Row& r : rows) cells.push_back({r.quantity, r.model, r.adult, r.note});
  return text_table(cells);
}

}  // namespace

std::string format_gait_report(const Timeline& tl, const GaitReport& r) {
  const Params& p = tl.spec.params;
  const bool phase1 = !traits(tl.spec.figure).alternates;
  std::string out = "Gait report: " + std::string(figure_name(tl.spec.figure)) + ", " +
                    std::to_string(r.steps) + (r.steps == 1 ? " step" : " steps") + ", " +
                    ik_mode_name(tl.spec.ik) + " IK, " + fall_model_name(tl.spec.fall) +
                    " fall (L = " + fmt::format("{:.3g}", p.L) +
                    " m, s = " + fmt::format("{:.3g}", p.s) + " m, N = " + std::to_string(p.N) +
                    ", dt = " + fmt::format("{:.3g}", p.dt) + " s)\n\n";
  std::vector<Row> rows = {
      {"quantity", "model", "adult walking", "what it means"},
      {"step length", fmt::format("{:.3f} m", r.step_length), "0.6 … 0.8 m [P]",
       "swing foot ahead of the stance foot at touch-down (= s)"},
      {"stride length", fmt::format("{:.3f} m", r.stride_length), "1.2 … 1.6 m [P]",
       phase1 ? "one cycle = one right step (phase 1)" : "one cycle = a right and a left step"},
      {"step time", fmt::format("{:.3f} s", r.step_time), "0.50 … 0.60 s [P]",
       seed_states_joined(" + ") + ", frames · dt"},
      {"cadence", fmt::format("{:.1f} steps/min", r.cadence), "100 … 120 steps/min [P, W]",
       "60 / step time: raise it with a smaller N or dt"},
      {"walking speed", fmt::format("{:.3f} m/s", r.speed), "1.2 … 1.4 m/s [P, W]",
       "hip advance / time"},
      {"Froude number", fmt::format("{:.3f}", r.froude), "≈ 0.25 [A]",
       "speed² / (g · 2L): size-free speed"},
      {"hip θ range", deg_range(r.hip_min, r.hip_max), "−10 … +30° [P]",
       "thigh from the body's down axis, + is flexion"},
      {"thigh from vertical", deg_range(r.thigh_min, r.thigh_max), "−10 … +30° [P]",
       "θ − pitch: the body leans with the stance leg"},
      {"knee ζ range", deg_range(r.knee_min, r.knee_max), "0 … 60° [P]", "knee bend, both legs"},
      {"knee peak in swing", fmt::format("{:.1f}°", degrees(r.knee_swing_peak)), "≈ 60° [P]",
       phase1 ? "largest ζ of the swing leg in lift and step"
              : "largest ζ of the swing leg in lift and step, the trailing leg in the pull-up"},
      {"swing foot height", fmt::format("{:.3f} m", r.swing_foot_peak),
       "toe clears 0.01 … 0.02 m [W92]", "model: peak, L(1 − cos θ₁); people skim the floor"},
      {"trailing foot height", fmt::format("{:.3f} m", r.trailing_foot_peak), "—",
       phase1 ? "the dragged stick (phase 1)" : "arc of `clearance` in the pull-up"},
      {"double support", fmt::format("{:.1f} %", 100 * r.double_support), "≈ 20 % [P]",
       "time with both feet planted (frame intervals; holds, repeated poses, left out)"},
  };
  if (r.arms) {
    rows.push_back({"arm swing range", deg_range(r.arm_min, r.arm_max), "—",
                    "upper arm from the down axis, opposite the same-side thigh"});
  }
  out += table(rows);

  out += "\nHow long each state lasts (mean per step):\n\n";
  std::vector<Row> states = {{"state", "frames", "seconds", "share of the step"}};
  for (const StateInfo& row : kSeedStates) {
    const StateDuration& d = r.states[static_cast<size_t>(row.kind)];
    states.push_back({fmt::format("{} ({})", row.name, row.label), fmt::format("{:.1f}", d.frames),
                      fmt::format("{:.3f} s", d.seconds), fmt::format("{:.1f} %", d.percent)});
  }
  out += table(states);
  out +=
      "\n  People: stance 60 %, swing 40 % of the cycle [P]; here the swing leg is off the\n"
      "  ground in lift and step, and (phase 2+) the trailing leg in the pull-up.\n"
      "  " +
      frame_counts_text() +
      "\n"
      "\nSources: [P] Perry & Burnfield, Gait Analysis, 2nd ed., 2010. [W] Winter, Biomechanics\n"
      "and Motor Control of Human Movement, 4th ed., 2009. [W92] Winter, Phys. Ther. 72:45, 1992.\n"
      "[A] Alexander, Science 308:58, 2005.\n";
  return out;
}

}  // namespace walk
