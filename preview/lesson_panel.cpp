#include "preview/lesson_panel.h"

namespace preview {

LessonPanel::LessonPanel(const walk::Lesson& lesson) : title_(lesson.title) {
  for (const walk::LessonState& state : lesson.states) {
    narratives_[static_cast<size_t>(state.state)] = state.narrative;
    equations_[static_cast<size_t>(state.state)] = state.equation;
  }
}

LessonPanel LessonPanel::load(const std::string& path) {
  return LessonPanel(walk::load_lesson(path));
}

}  // namespace preview
