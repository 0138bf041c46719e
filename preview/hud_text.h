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

// The HUD's essentials, for the strip left of it while the parameter panel covers the HUD's
// column (at 640x480 the panel hid the whole HUD): the state and its frame ("3 step · frame
// 13 of 25"), then the equation its IK target comes from (or the state's equations).
std::vector<HudLine> hud_strip_lines(const walk::Frame& frame);

// The leg whose angle with the ground α is, where the overlay draws α's fan: the stance leg
// (the swing leg's other) in the lift and the step and in a natural walk, but in the pull-up
// the leg that has just stepped and is planted (docs/conventions.md; the fan was drawn at
// the trailing foot there, a 101° fan on a leg at 60°).
walk::Side alpha_side(const walk::Frame& frame);

// printf-style formatting for the panels preview/gl draws (through fmt, so no buffer
// limits the text); new code writes fmt::format, whose format strings are checked when
// the program is compiled.
template <typename... Args>
std::string printf_string(const char* format, const Args&... args) {
  return fmt::sprintf(format, args...);
}

}  // namespace preview
