#include "preview/lesson_panel.h"

#include <toml++/toml.h>

#include "solver/model/input_error.h"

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
  for (walk::StateKind state : {walk::StateKind::Rest, walk::StateKind::Lift, walk::StateKind::Step,
                                walk::StateKind::Pullup}) {
    const auto entry = root["states"][walk::state_name(state)];
    panel.narratives_[static_cast<size_t>(state)] = entry["narrative"].value_or(std::string{});
    panel.equations_[static_cast<size_t>(state)] = entry["equation"].value_or(std::string{});
  }
  return panel;
}

}  // namespace preview
