// The words and numbers of the head-up panel, as lines of text: what a class reads about
// the frame on the screen. Pure, so tests can check it without a window.
#pragma once

#include <fmt/printf.h>

#include <string>
#include <vector>

#include "solver/model/timeline.h"

namespace preview {

enum class LineStyle { Title, Heading, Body, Dim };

struct HudLine {
  std::string text;
  LineStyle style = LineStyle::Body;
};

std::vector<HudLine> hud_lines(const walk::Timeline& timeline, const walk::Frame& frame);

// printf-style formatting for the panels preview/gl draws (through fmt, so no buffer
// limits the text); new code writes fmt::format, whose format strings are checked when
// the program is compiled.
template <typename... Args>
std::string printf_string(const char* format, const Args&... args) {
  return fmt::sprintf(format, args...);
}

}  // namespace preview
