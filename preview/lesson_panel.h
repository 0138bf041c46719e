// The lesson's words for the class: its title and, per state, the narrative (and the
// equation) the panel shows while that state plays. Reads only `title` and
// `[states.<name>] narrative / equation` and ignores everything else, so it keeps working
// while the lesson format grows.
#pragma once

#include <array>
#include <string>

#include "solver/model/timeline.h"

namespace preview {

class LessonPanel {
 public:
  // Throws walk::InputError "FILE:LINE: ..." when the file cannot be read or parsed.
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
  std::array<std::string, walk::kStateCount> narratives_, equations_;
};

}  // namespace preview
