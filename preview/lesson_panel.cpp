#include "preview/lesson_panel.h"

#include <toml++/toml.h>

#include "solver/base/input_error.h"

namespace preview {

LessonPanel LessonPanel::load(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw walk::InputError("--lesson " + path + ":" + std::to_string(e.source().begin.line) + ": " +
                           std::string(e.description()));
  }
  LessonPanel panel;
  panel.title_ = root["title"].value_or(std::string{});
  // Every state the timeline can show, the natural gait's double and single support too
  // (lesson 9's [states.double]: read only the seed's four, the panel indexed past its
  // arrays there and the class view crashed as the walk left its first rest).
  for (const auto& [state, name] : walk::kStateNames) {
    const auto entry = root["states"][name];
    panel.narratives_[static_cast<size_t>(state)] = entry["narrative"].value_or(std::string{});
    panel.equations_[static_cast<size_t>(state)] = entry["equation"].value_or(std::string{});
  }
  return panel;
}

}  // namespace preview
