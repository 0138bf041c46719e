// The state table: every state and phase has one complete row, in the enum's order, and
// the machine walks the seed's rows, for as many frames as they say.
#include <catch2/catch.hpp>

#include <set>
#include <string>

#include "solver/model/state_info.h"
#include "solver/model/state_machine.h"
#include "solver/model/timeline.h"

using namespace walk;

namespace {

// Every enumerator of StateKind, by a switch the compiler checks is complete (-Wswitch is an
// error here): a new state does not compile until it is listed here, nor then until it has
// its row (the static_assert below).
constexpr bool is_enumerator(StateKind kind) {
  switch (kind) {
    case StateKind::Rest:
    case StateKind::Lift:
    case StateKind::Step:
    case StateKind::Pullup:
    case StateKind::Double:
    case StateKind::Single:
      return true;
  }
  return false;
}

constexpr bool every_enumerator_has_a_row() {
  for (int i = 0; i < kStateCount; ++i) {
    if (!is_enumerator(static_cast<StateKind>(i))) return false;
  }
  // The enumerators run 0, 1, …: the first value past the rows is none of them.
  return !is_enumerator(static_cast<StateKind>(kStateCount));
}
static_assert(every_enumerator_has_a_row(), "a StateKind without its row in state_info.h");

WalkSpec seed_walk(FigureKind figure, int steps) {
  WalkSpec spec;
  spec.figure = figure;
  spec.params = default_params(figure);
  spec.steps = steps;
  return spec;
}

}  // namespace

TEST_CASE("every state has one row, in the enum's order, named as kStateNames names it") {
  REQUIRE(kStateNames.size() == static_cast<size_t>(kStateCount));
  std::set<std::string> names, labels;
  for (int i = 0; i < kStateCount; ++i) {
    const auto kind = static_cast<StateKind>(i);
    const StateInfo& row = state_info(kind);
    INFO(row.name);
    CHECK(row.kind == kind);
    CHECK(kStateNames[static_cast<size_t>(i)].value == kind);
    CHECK(std::string(state_name(kind)) == row.name);
    CHECK(parse_state(row.name) == kind);
    CHECK(names.insert(row.name).second);
    CHECK(labels.insert(row.label).second);
    CHECK_FALSE(std::string(row.word).empty());
    CHECK_FALSE(std::string(row.equations).empty());
    CHECK(state_equations(kind) == std::string(row.label) + ": " + row.equations);
    CHECK(row.key_frame >= 0.0);
    CHECK(row.key_frame <= 1.0);
    CHECK(row.fill != row.ink);
  }
}

TEST_CASE("the seed's rows run their states, numbered 1-4, the natural gait's phases are its own") {
  int number = 0;
  for (const StateInfo& row : kSeedStates) {
    INFO(row.name);
    CHECK(row.seed_number == ++number);
    CHECK(state_label(row.kind) == "State " + std::to_string(number));
    CHECK(row.run != nullptr);
    CHECK(row.frames != nullptr);
    CHECK_FALSE(std::string(row.frames_term).empty());
  }
  for (const StateInfo& row : kNaturalPhases) {
    INFO(row.name);
    CHECK(row.seed_number == 0);
    CHECK(row.run == nullptr);
    CHECK_FALSE(row.hold);
  }
}

TEST_CASE("a seed walk runs the rows in order, for the frames they say") {
  for (FigureKind figure : {FigureKind::Monster, FigureKind::Monster2, FigureKind::Stick}) {
    const WalkSpec spec = seed_walk(figure, 3);
    const Timeline tl = solve_walk(spec);
    INFO(figure_name(figure));
    // Each step's spans are the rows in order; the walk ends in one more rest.
    REQUIRE(tl.spans.size() == kSeedStates.size() * 3 + 1);
    for (size_t k = 0; k + 1 < tl.spans.size(); ++k) {
      CHECK(tl.spans[k].state == kSeedStates[k % kSeedStates.size()].kind);
    }
    CHECK(tl.spans.back().state == StateKind::Rest);
    const bool trailing_knee = traits(figure).left_knee;
    const double alpha1 = tl.frames[static_cast<size_t>(tl.spans[2].last)].alpha;
    for (const StateSpan& span : tl.spans) {
      const StateInfo& row = state_info(span.state);
      CHECK(span.last - span.first + 1 == row.frames(spec.params, trailing_knee, alpha1));
    }
  }
}

TEST_CASE("a walk's states are its gait's rows") {
  for (Gait gait : {Gait::Seed, Gait::Natural}) {
    WalkSpec spec = seed_walk(FigureKind::Stick, 3);
    spec.gait = gait;
    const Timeline tl = solve_walk(spec);
    std::set<StateKind> listed, seen;
    for (const StateInfo* row : gait_states(gait)) listed.insert(row->kind);
    for (const StateSpan& span : tl.spans) seen.insert(span.state);
    CHECK(seen == listed);
  }
}

TEST_CASE("the frame cap's message spells out the rows' frames") {
  // 1 + 1000 · (1 + 100 + 100 + 100) frames: the rows' frames, summed as the machine runs them.
  WalkSpec spec = seed_walk(FigureKind::Monster2, kMaxSteps);
  spec.params.N = 100;
  spec.params.dt = 0.0025;  // the fall as long as at the defaults
  CHECK_THROWS_WITH(
      validate_walk(spec),
      Catch::Contains("the walk would have 301001 frames, more than the 250000 a walk "
                      "may have (steps × (2N + pull-up + 1) + 1)"));
}
