// Checking a lesson's worked examples against the solver: each example's probe (probe.h)
// is evaluated on the example's walk — solved once per distinct walk — and compared with
// the value its derivation gives. walk-solve --lesson prints the report; the test suite
// runs one example per ctest test.
#pragma once

#include <string>
#include <vector>

#include "solver/base/number_text.h"  // full_number, the precision of the report
#include "solver/course/lesson.h"

namespace walk {

struct ExampleResult {
  const LessonExample* example = nullptr;
  WalkSpec walk;        // the walk it ran on
  double actual = 0.0;  // the probe's value (NaN when it could not be evaluated)
  bool passed = false;
  std::string error;  // why it could not be evaluated (a bad probe, an unsolvable walk)
};

struct LessonReport {
  std::vector<ExampleResult> results;
  int passed = 0, failed = 0;
  bool ok() const { return failed == 0; }
};

// Checks every example, or only the one with id `only` (InputError when there is none).
LessonReport check_lesson(const Lesson& lesson, const std::string& only = "");

// One line per example ("passed  lift-end-x  lift.end.foot_r.x = 0.321393804843 (expected
// 0.3213938048, tolerance 1e-09)") and a summary line.
std::string format_report(const Lesson& lesson, const LessonReport& report);

}  // namespace walk
