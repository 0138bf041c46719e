#include "timeline.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "input_error.h"

namespace walk {

namespace {
constexpr std::array<const char*, 4> kStateNames = {"rest", "lift", "step", "pullup"};
}

const char* state_name(StateKind state) {
  return kStateNames[static_cast<size_t>(state)];
}

StateKind parse_state(const std::string& name) {
  for (size_t i = 0; i < kStateNames.size(); ++i) {
    if (name == kStateNames[i]) return static_cast<StateKind>(i);
  }
  std::string message = "unknown state '" + name + "' (allowed: rest, lift, step, pullup)";
  const std::string guess = nearest_name(name, {"rest", "lift", "step", "pullup"});
  if (!guess.empty()) message += "; did you mean '" + guess + "'?";
  throw InputError(message);
}

int seed_state_number(StateKind state) {
  return static_cast<int>(state) + 1;
}

const char* state_equations(StateKind state) {
  switch (state) {
    case StateKind::Rest:
      return "State 1: at rest (Fig. 1)";
    case StateKind::Lift:
      return "State 2: eqs. (1)-(6)";
    case StateKind::Step:
      return "State 3: eqs. (7)-(10)";
    case StateKind::Pullup:
      return "State 4: eqs. (11)-(14)";
  }
  return "";
}

const Frame& Timeline::at_state(StateKind state, double fraction, int step) const {
  if (!(fraction >= 0.0 && fraction <= 1.0)) {
    throw InputError("--at fraction " + format_number(fraction) +
                     " is out of range; allowed [0, 1]");
  }
  for (const StateSpan& span : spans) {
    if (span.state != state || span.step != step) continue;
    const int count = span.last - span.first;
    const int offset = static_cast<int>(std::lround(fraction * count));
    return frames[static_cast<size_t>(span.first + std::clamp(offset, 0, count))];
  }
  throw InputError(std::string("the walk has no state '") + state_name(state) + "' in step " +
                   std::to_string(step));
}

}  // namespace walk
