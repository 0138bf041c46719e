#include "solver/cli/lesson_command.h"

#include <CLI/CLI.hpp>

#include <ostream>

#include "solver/base/input_error.h"
#include "solver/cli/option_checks.h"
#include "solver/course/handout.h"
#include "solver/course/lesson.h"
#include "solver/course/lesson_check.h"

namespace walk {

void add_lesson_options(CLI::App& app, LessonCommand& command) {
  // Both act on a lesson: without --lesson the parse stops ("--example requires --lesson")
  // instead of ignoring them.
  CLI::Option* lesson = app.get_option("--lesson");
  check_not_empty(app.add_option("--example", command.example,
                                 "with --lesson: check only the worked example with this id"))
      ->needs(lesson);
  check_not_empty(
      app.add_option("--handout", command.handout,
                     "with --lesson: write an HTML handout (index.html + images) to this folder"))
      ->needs(lesson);
}

int run_lesson_command(const LessonCommand& command, const Lesson& lesson, const Timeline& timeline,
                       std::ostream& report) {
  const LessonReport checked = check_lesson(lesson, command.example);
  report << format_report(lesson, checked);
  if (!command.handout.empty()) {
    const std::string page = write_handout(lesson, checked, timeline, command.handout);
    report << "handout: " << escaped_text(page, kMaxPathShown) << "\n";
  }
  return checked.ok() ? 0 : 1;
}

}  // namespace walk
