#include "lesson.h"

#include <toml++/toml.h>

#include "input_error.h"

namespace walk {

namespace {
std::string where(const std::string& path, const toml::source_region& region) {
  return path + ":" + std::to_string(region.begin.line);
}
}  // namespace

Lesson load_lesson(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
  Lesson lesson;
  lesson.path = path;
  lesson.title = root["title"].value_or(std::string{});
  if (const toml::table* walk_table = root["walk"].as_table()) {
    if (auto figure = (*walk_table)["figure"].value<std::string>()) {
      lesson.walk.figure = parse_figure(*figure);
    }
    lesson.walk.params = default_params(lesson.walk.figure);
    lesson.walk.steps = (*walk_table)["steps"].value_or(1);
    if (auto ik = (*walk_table)["ik"].value<std::string>()) lesson.walk.ik = parse_ik_mode(*ik);
    if (auto fall = (*walk_table)["fall"].value<std::string>()) {
      lesson.walk.fall = parse_fall_model(*fall);
    }
    if (const toml::table* params = (*walk_table)["params"].as_table()) {
      for (const auto& [key, node] : *params) {
        const auto value = node.value<double>();
        const std::string at = where(path, node.source());
        if (!value)
          throw InputError(at + ": walk.params." + std::string(key.str()) + " is not a number");
        set_param(lesson.walk.params, key.str(), *value, at);
      }
    }
  }
  return lesson;
}

}  // namespace walk
