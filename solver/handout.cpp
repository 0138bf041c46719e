#include "handout.h"

namespace walk {
std::string equation_mathml(const std::string& text) {
  return text;
}
std::string write_handout(const Lesson&, const LessonReport&, const Timeline&,
                          const std::string& dir) {
  return dir + "/index.html";
}
}  // namespace walk
