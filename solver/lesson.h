// A lesson: a TOML file in lessons/ with a walk (figure, parameters, steps, modes), a
// narrative per state, questions, and worked examples the test suite checks against the
// solver. lessons/README.md documents the format.
#pragma once

#include <string>
#include <vector>

#include "timeline.h"

namespace walk {

struct Lesson {
  std::string path;
  std::string title;
  WalkSpec walk;
  std::vector<std::pair<StateKind, std::string>> narrative;  // per state, for the preview
};

// Loads a lesson; throws InputError "FILE:LINE: ..." for syntax errors, unknown keys (with
// the nearest valid one), out-of-range values and missing fields.
Lesson load_lesson(const std::string& path);

}  // namespace walk
