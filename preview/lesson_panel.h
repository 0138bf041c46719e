// The lesson's words for the class: its title and, per state, the narrative (and the
// equation) the panel shows while that state plays, as load_lesson (solver/course) reads
// them: the one reader of lesson files.
#pragma once

#include <array>
#include <string>

#include "solver/course/lesson.h"
#include "solver/model/timeline.h"

namespace preview {

class LessonPanel {
 public:
  explicit LessonPanel(const walk::Lesson& lesson);
  // Throws walk::InputError "FILE:LINE: ..." when the file cannot be read or is no lesson.
  static LessonPanel load(const std::string& path);

  const std::string& title() const { return title_; }
  // "" when the lesson says nothing about this state.
  const std::string& narrative(walk::StateKind state) const {
    return narratives_[static_cast<size_t>(state)];
  }
  const std::string& equation(walk::StateKind state) const {
    return equations_[static_cast<size_t>(state)];
  }

 private:
  std::string title_;
  // Every state the timeline can show, the natural gait's double and single support too
  // (lesson 9's [states.double]: with only the seed's four, the panel indexed past its
  // arrays there and the class view crashed as the walk left its first rest).
  std::array<std::string, walk::kStateCount> narratives_, equations_;
};

}  // namespace preview
