// walk-solve --lesson: check a lesson's worked examples against the solver and, with
// --handout DIR, write its HTML handout.
//
//   walk-solve --lesson F                 prints one line per worked example (passed/FAILED,
//                                         expected, actual, tolerance) on standard output
//   walk-solve --lesson F -o T.csv        also writes the timeline (with -o or --format the
//                                         report goes to standard error instead)
//   walk-solve --lesson F --example ID    checks only that example
//   walk-solve --lesson F --handout DIR   writes DIR/index.html (+ key-frame images)
//
// Exit status: 0 when every checked example passed, 1 when any failed (a known solver bug
// included: it is still a failure), 2 for bad input (the lesson file, an unknown example).
// The examples always run on the lesson's own walk: --set and --figure change only the
// timeline that is written and drawn, never what a worked example is checked against.
#pragma once

#include <iosfwd>
#include <string>

#include "solver/model/timeline.h"

namespace CLI {
class App;
}

namespace walk {

struct Lesson;

struct LessonCommand {
  std::string lesson;   // the lesson file (walk-solve's --lesson)
  std::string example;  // check only this example's id
  std::string handout;  // folder for the handout
};

// --example and --handout; each needs the --lesson option that add_walk_options adds first
// (walk_options.h), so that one given without a lesson is bad input (exit 2), not ignored.
void add_lesson_options(CLI::App& app, LessonCommand& command);

// Runs the checks (and the handout) of `lesson`, the file command.lesson names as walk-solve
// loaded it once for both its walk and this; `timeline` is the walk walk-solve solved.
// Returns the exit status above.
int run_lesson_command(const LessonCommand& command, const Lesson& lesson, const Timeline& timeline,
                       std::ostream& report);

}  // namespace walk
