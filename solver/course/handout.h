// The handout of a lesson: one HTML page a teacher can print or put online, with the
// narrative per state, the equations in MathML, the worked examples as a table with the
// solver's verdict, the joint-angle plot, the questions, and ray-traced key frames where
// walk-render is installed beside walk-solve.
#pragma once

#include <string>

#include "solver/course/lesson.h"
#include "solver/course/lesson_check.h"
#include "solver/model/timeline.h"

namespace walk {

// walk-render beside the running program (walk-solve), or "" when there is none.
std::string walk_render_beside();

// Writes DIR/index.html, DIR/angles.svg and, when `walk_render` runs, DIR/<state>.png key
// frames (an empty or failing walk_render leaves a note in the page instead); creates DIR.
// Returns the page's path. Throws InputError when DIR cannot be written.
std::string write_handout(const Lesson& lesson, const LessonReport& report,
                          const Timeline& timeline, const std::string& dir,
                          const std::string& walk_render = walk_render_beside());

}  // namespace walk
