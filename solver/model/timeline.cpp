#include "solver/model/timeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>

#include "solver/base/input_error.h"

namespace walk {

const char* state_name(StateKind state) {
  return name_of(kStateNames, state);
}

StateKind parse_state(const std::string& name) {
  return parse_enum(kStateNames, name, "state");
}

const char* gait_name(Gait gait) {
  return name_of(kGaitNames, gait);
}

Gait parse_gait(const std::string& name) {
  return parse_enum(kGaitNames, name, "gait");
}

std::vector<const StateInfo*> gait_states(Gait gait) {
  std::vector<const StateInfo*> rows;
  if (gait == Gait::Natural) {
    rows.push_back(&state_info(StateKind::Rest));
    for (const StateInfo& row : kNaturalPhases) rows.push_back(&row);
  } else {
    for (const StateInfo& row : kSeedStates) rows.push_back(&row);
  }
  return rows;
}

int seed_state_number(StateKind state) {
  return state_info(state).seed_number;
}

std::string state_label(StateKind state) {
  return state_info(state).label;
}

std::string describe_frame(StateKind state, int step, int i, int n) {
  const StateInfo& row = state_info(state);
  std::string text =
      std::string("the ") + row.name + " (" + row.label + ") of step " + std::to_string(step);
  if (!row.hold) text += ", frame " + std::to_string(i) + " of " + std::to_string(n);
  return text;
}

std::string state_equations(StateKind state) {
  const StateInfo& row = state_info(state);
  return std::string(row.label) + ": " + row.equations;
}

StateAt parse_state_at(const std::string& text) {
  const size_t colon = text.find(':');
  if (colon == std::string::npos) {
    throw InputError("--at " + text + " is not STATE:FRACTION[:STEP] (e.g. step:0.5)");
  }
  StateAt at{parse_state(text.substr(0, colon)), 0.0, 0};
  std::string rest = text.substr(colon + 1);
  if (const size_t second = rest.find(':'); second != std::string::npos) {
    const std::optional<double> step = parse_whole_number(rest.substr(second + 1));
    if (!step || *step != std::floor(*step) || *step < 0.0 || *step > kMaxSteps) {
      throw InputError("--at " + text + ": the step must be a whole number in [0, " +
                       std::to_string(kMaxSteps - 1) + "]");
    }
    at.step = static_cast<int>(*step);
    rest = rest.substr(0, second);
  }
  const std::optional<double> fraction = parse_whole_number(rest);
  if (!fraction || !(*fraction >= 0.0 && *fraction <= 1.0)) {
    throw InputError("--at " + text + ": the fraction must be a number in [0, 1]");
  }
  at.fraction = *fraction;
  return at;
}

StateAt mid_stride(Gait gait) {
  return {gait == Gait::Natural ? StateKind::Single : StateKind::Step, 0.5, 0};
}

const Frame& Timeline::at_state(StateKind state, double fraction, int step) const {
  if (!(fraction >= 0.0 && fraction <= 1.0)) {
    throw InputError("--at fraction " + format_number(fraction) +
                     " is out of range; allowed [0, 1]");
  }
  for (const StateSpan& span : spans) {
    if (span.state != state || span.step != step) continue;
    if (state_info(span.state).hold) return frames[static_cast<size_t>(span.first)];
    // Frames i = 0 … n of the state, its i = 0 the frame before its first (state.h).
    const int n = span.last - span.first + 1;
    const int i = std::clamp(static_cast<int>(std::lround(fraction * n)), 0, n);
    return frames[static_cast<size_t>(span.first - 1 + i)];
  }
  // What the walk has instead: the steps with this state, or the states it has at all.
  int first = -1, last = -1;
  std::string states;  // in the order the walk reaches them
  std::array<bool, kStateCount> seen{};
  for (const StateSpan& span : spans) {
    if (span.state == state) {
      if (first < 0) first = span.step;
      last = span.step;
    }
    if (!std::exchange(seen[static_cast<size_t>(span.state)], true)) {
      states += (states.empty() ? "" : ",") + std::string(state_name(span.state));
    }
  }
  const std::string where = std::string("the walk has no state '") + state_name(state) + "'";
  if (first < 0) {
    throw InputError(where + " (a " + gait_name(spec.gait) + " gait); allowed " + states);
  }
  throw InputError(where + " in step " + std::to_string(step) + "; allowed steps [" +
                   std::to_string(first) + ", " + std::to_string(last) + "]");
}

}  // namespace walk
