#include "solver/model/state_machine.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "solver/base/input_error.h"
#include "solver/model/arm_swing.h"
#include "solver/model/ground.h"
#include "solver/model/natural_gait.h"
#include "solver/model/state1_rest.h"
#include "solver/model/state2_lift.h"
#include "solver/model/state3_step.h"

namespace walk {

namespace {

// Runs one of the seed's states (state1_rest.h … state4_pullup.h: its row's run_*).
void run_state(const State& state, WalkContext& ctx, WalkCursor& cursor) {
  state_info(state.kind).run(state, ctx, cursor);
}

// The seed's messages print angles to 0.001°, and a smaller one by its own digits.
std::string deg(double radians_value) {
  return format_degrees(degrees(radians_value), 3, TinyAngles::Shown);
}

void validate_fall(const WalkSpec& spec, const std::vector<double>& alphas) {
  const Params& p = spec.params;
  for (size_t i = 1; i < alphas.size(); ++i) {
    const double t = static_cast<double>(i) * p.dt;
    if (alphas[i] > kPi / 2 + 1e-12) {
      throw InputError("the fall tips the body backward: alpha = " + deg(alphas[i]) +
                       " > 90° at t = " + format_number(t) +
                       " s; alpha must not rise above 90° (make c1 <= 0, or c2 more negative)");
    }
    if (alphas[i] <= 0.0) {
      throw InputError("the fall lays the body flat: alpha = " + deg(alphas[i]) + " at t = " +
                       format_number(t) + " s; make c1 or c2 less negative, or dt or N smaller");
    }
  }
  if (spec.fall == FallModel::Pendulum && std::abs(p.c1) < 1e-12) {
    throw InputError(
        "c1 = 0 with --fall pendulum: an upright pendulum at rest never falls; "
        "give it a push-off, e.g. --set c1=-30 (deg/s)");
  }
}

// Every State 3 target must be within the swing leg's reach from the hip at that frame's α,
// and not so close that the knee would fold past zeta_max.
void validate_reach(const WalkSpec& spec, const std::vector<double>& alphas) {
  const Params& p = spec.params;
  const Vec2 start = lift_end(p.L, p.theta1), end = step_end(p.s);
  const double reach = 2 * p.L;
  const double fold = 2 * p.L * std::cos(p.zeta_max / 2);
  // The end of the fall first: that is where a too-long step shows, and what to change
  // (s, or a deeper fall) is clearest there. Then every frame on the way.
  for (int k = 0; k <= p.N; ++k) {
    const int i = k == 0 ? p.N : k;
    const double alpha = alphas[static_cast<size_t>(i)];
    const Vec2 hip = step_hip(p.L, alpha);
    const Vec2 target = lerp(start, end, step_fraction(i, p.N));
    const double distance = (target - hip).norm();
    if (distance > reach * (1 + 1e-12)) {
      const double s_max = hip.x() + std::sqrt(std::max(0.0, reach * reach - hip.y() * hip.y()));
      const std::string where =
          i == p.N ? "at the end of the fall (alpha1 = " + deg(alpha) + ")"
                   : "at frame " + std::to_string(i) + " of the step (alpha = " + deg(alpha) + ")";
      throw InputError("s = " + format_metres(p.s) + " is out of reach " + where +
                       ": the foot target is " + format_metres(distance) +
                       " from the hip but the leg reaches 2L = " + format_metres(reach) +
                       " (short by " + format_metres(distance - reach) + "); " +
                       (i == p.N ? "use s <= " + format_metres(s_max) +
                                       ", or let the body fall further (more negative c1 or c2)"
                                 : "use a smaller s, or a larger theta1"));
    }
    if (i == p.N && hip.x() >= p.s) {
      throw InputError("the fall carries the hip past the landing spot: at alpha1 = " + deg(alpha) +
                       " the hip is at x = " + format_metres(hip.x()) + " but s = " +
                       format_metres(p.s) + "; the pull-up would move the body backward (use s > " +
                       format_metres(hip.x()) + ", or a shallower fall: c1, c2 closer to 0)");
    }
    if (distance < fold * (1 - 1e-12)) {
      throw InputError("theta1 = " + deg(p.theta1) + " folds the knee past zeta_max = " +
                       deg(p.zeta_max) + " at frame " + std::to_string(i) +
                       " of the step; use a smaller theta1 or a larger zeta_max");
    }
  }
}

// How many frames the walk has: per step each seed state's frames (a rest, a lift and a
// step of N frames, a pull-up of N or more), and the closing rest.
double frame_count(const WalkSpec& spec, double alpha1) {
  const bool trailing_knee = traits(spec.figure).left_knee;
  auto frames = [&](const StateInfo& row) {
    return static_cast<double>(row.frames(spec.params, trailing_knee, alpha1));
  };
  double per_step = 0.0;
  for (const StateInfo& row : kSeedStates) per_step += frames(row);
  return frames(state_info(StateKind::Rest)) + spec.steps * per_step;
}

// frame_count as a formula, from the rows' terms: "steps × (2N + pull-up + 1) + 1" (like
// terms counted, the numbers summed last).
std::string frame_count_formula() {
  std::vector<std::pair<std::string, int>> terms;  // a term and how many rows have it
  int constant = 0;
  for (const StateInfo& row : kSeedStates) {
    const std::string term = row.frames_term;
    if (std::all_of(term.begin(), term.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      constant += std::stoi(term);
      continue;
    }
    auto same =
        std::find_if(terms.begin(), terms.end(), [&](const auto& t) { return t.first == term; });
    if (same == terms.end()) {
      terms.emplace_back(term, 1);
    } else {
      ++same->second;
    }
  }
  std::string sum;
  for (const auto& [term, count] : terms) {
    sum += (sum.empty() ? "" : " + ") + (count > 1 ? std::to_string(count) : "") + term;
  }
  if (constant > 0) sum += (sum.empty() ? "" : " + ") + std::to_string(constant);
  return "steps × (" + sum + ") + " + state_info(StateKind::Rest).frames_term;
}

// Each span's seam: the largest joint move from the frame before it into its first frame.
void measure_seams(Timeline& timeline) {
  for (StateSpan& span : timeline.spans) {
    if (span.first == 0) continue;
    span.seam = largest_move(timeline.frames[static_cast<size_t>(span.first - 1)].joints,
                             timeline.frames[static_cast<size_t>(span.first)].joints);
  }
}

}  // namespace

void validate_walk(const WalkSpec& spec) {
  if (spec.gait == Gait::Natural) return validate_natural_walk(spec);
  validate_ranges(spec.params, spec.figure);
  if (spec.steps < 1 || spec.steps > kMaxSteps) {
    throw InputError("--steps = " + std::to_string(spec.steps) + " is out of range; allowed [1, " +
                     std::to_string(kMaxSteps) + "]");
  }
  const Params& p = spec.params;
  // The lift ends with the shin hanging straight down: the knee bent by exactly θ₁ (eq. 2).
  if (p.theta1 > p.zeta_max) {
    throw InputError("theta1 = " + deg(p.theta1) + " is more than zeta_max = " + deg(p.zeta_max) +
                     ": the lift ends with the knee bent by theta1 (eq. 2); use theta1 <= " +
                     deg(p.zeta_max) + " or a larger zeta_max");
  }
  const std::vector<double> alphas = fall_angles(spec.params, spec.fall);
  validate_fall(spec, alphas);
  const double frames = frame_count(spec, alphas.back());
  if (frames > kMaxFrames) {
    throw InputError("the walk would have " + format_number(frames, 6) + " frames, more than the " +
                     std::to_string(kMaxFrames) + " a walk may have (" + frame_count_formula() +
                     "); use fewer --steps, a smaller N" +
                     (traits(spec.figure).left_knee ? "" : ", or a larger dtheta4"));
  }
  validate_reach(spec, alphas);
  // The phase-2 trailing foot arcs up by `clearance`: it must stay within the knee's fold.
  if (traits(spec.figure).left_knee && p.clearance > p.L) {
    throw InputError("clearance = " + format_metres(p.clearance) +
                     " is out of range; allowed [0, L = " + format_metres(p.L) +
                     "] (the trailing foot's arc in the pull-up)");
  }
}

Timeline solve_walk(const WalkSpec& spec) {
  if (spec.gait == Gait::Natural) return solve_natural_walk(spec);
  validate_walk(spec);
  Timeline timeline;
  timeline.spec = spec;
  const Params& p = spec.params;
  WalkContext ctx{spec, IkSettings::from(p), fall_angles(p, spec.fall), timeline};
  timeline.frames.reserve(static_cast<size_t>(frame_count(spec, ctx.alphas.back())));

  WalkCursor cursor;
  cursor.pose = rest_pose(p, cursor.origin);
  const bool alternates = traits(spec.figure).alternates;
  for (int k = 0; k < spec.steps; ++k) {
    // Phase 1 always steps with the right leg; from phase 2 on the legs take turns.
    const Side swing = (alternates && k % 2 == 1) ? Side::Left : Side::Right;
    for (const StateInfo& row : kSeedStates) run_state(State{row.kind, k, swing}, ctx, cursor);
  }
  // The walk ends at rest, shifted by K·s (one more State 1, as part of the last step).
  const Side last = (alternates && (spec.steps - 1) % 2 == 1) ? Side::Left : Side::Right;
  run_state(State{StateKind::Rest, spec.steps - 1, last}, ctx, cursor);
  swing_arms(timeline);
  measure_seams(timeline);
  require_above_ground(timeline);
  return timeline;
}

}  // namespace walk
