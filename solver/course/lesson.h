// A lesson: a TOML file in lessons/ with a walk (figure, parameters, steps, modes), a
// narrative per state, questions, and worked examples the test suite checks against the
// solver (lesson_check.h). lessons/README.md documents the format.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "solver/model/timeline.h"

namespace walk {

// What a lesson or an example changes of a walk, in the written units of the file:
// the figure, the gait, the modes, the number of steps, and parameters (NAME = value).
struct WalkOverrides {
  std::string figure, gait, ik, fall;  // empty: unchanged
  int steps = 0;                       // 0: unchanged
  std::vector<std::pair<std::string, double>> params;
  std::string where;  // "FILE:LINE" of the table, for messages

  // "gait = natural, theta1 = 40, ik = seed" — for the handout and the check report.
  std::string describe() const;
};

// Applies `overrides` to `base`. A new figure starts from that figure's defaults and then
// re-applies `base_params` (the lesson's own parameters), so an example that switches
// figure keeps the lesson's choices. Throws InputError prefixed with overrides.where.
WalkSpec apply_overrides(const WalkSpec& base, const WalkOverrides& base_params,
                         const WalkOverrides& overrides);

struct LessonState {
  StateKind state;
  std::string narrative;  // a few sentences a teacher can read aloud
  std::string equation;   // the state's equations as plain Unicode text (MathML in the handout)
};

struct LessonQuestion {
  std::string question, answer;
};

// A worked example: a quantity of the solver (named by a probe, see probe.h), the value a
// derivation by hand gives for it, and how close the solver must come.
struct LessonExample {
  std::string id;        // unique within the lesson; ctest's test name
  std::string title;     // what the example shows, one line
  std::string probe;     // e.g. "lift.end.foot_r.x" (probe.h)
  WalkOverrides inputs;  // what differs from the lesson's walk (may be empty)
  double expected = 0.0;
  double tolerance = 0.0;      // |actual − expected| ≤ tolerance passes
  std::string unit;            // of expected, for display ("m", "deg", "")
  std::vector<int> equations;  // the seed's equations it exercises, 1–14
  std::string derivation;      // the hand derivation of `expected`
  std::string solver_bug;      // non-empty: a known solver bug makes this fail (reported)
  int line = 0;
};

struct Lesson {
  std::string path;
  std::string title;
  std::string summary;  // an opening paragraph
  WalkSpec walk;
  WalkOverrides walk_overrides;  // the [walk] table as written (figure, modes, params)
  std::vector<LessonState> states;
  std::vector<LessonQuestion> questions;
  std::vector<LessonExample> examples;

  // The walk an example runs on: the lesson's walk with the example's inputs applied.
  WalkSpec example_walk(const LessonExample& example) const;
};

// Loads a lesson strictly; throws InputError "FILE:LINE: ..." for syntax errors, unknown
// keys (with the nearest valid one), out-of-range values, bad probes and missing fields.
Lesson load_lesson(const std::string& path);

}  // namespace walk
