// A flat drawing in window pixels (origin top-left): rectangles, polylines and texts, in the
// order drawn. The class view's 2-D overlays that have geometry (the angle plot, the side
// view's ruler and footprints) are computed as one, so tests can measure what is drawn
// without a display and preview/gl draws exactly it.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "preview/palette.h"

namespace preview {

struct ScreenRect {
  ScreenRect(double x_, double y_, double width_, double height_, const Rgb& colour_,
             float opacity_ = 1.0f)
      : x(x_), y(y_), width(width_), height(height_), colour(colour_), opacity(opacity_) {}
  double x, y, width, height;
  Rgb colour;
  float opacity;
};

// A dash pattern as OpenGL's line stipple has it: 16 bits, each `factor` pixels long.
struct Stipple {
  std::uint16_t pattern = 0xffff;  // solid
  int factor = 1;
};
// The stipple nearest a dash array (on, off, on, off … in pixels; empty: solid).
Stipple stipple_of(const std::vector<double>& dash);

struct ScreenLine {
  ScreenLine(std::vector<glm::dvec2> points_, const Rgb& colour_, double width_ = 1.0,
             Stipple stipple_ = {}, float opacity_ = 1.0f)
      : points(std::move(points_)),
        colour(colour_),
        width(width_),
        stipple(stipple_),
        opacity(opacity_) {}
  std::vector<glm::dvec2> points;
  Rgb colour;
  double width;
  Stipple stipple;
  float opacity;
};

enum class Anchor { Start, Middle, End };

struct ScreenText {
  ScreenText(glm::dvec2 at_, std::string text_, double px_, const Rgb& colour_,
             Anchor anchor_ = Anchor::Start)
      : at(at_), text(std::move(text_)), px(px_), colour(colour_), anchor(anchor_) {}
  glm::dvec2 at;  // the baseline's anchor
  std::string text;
  double px;
  Rgb colour;
  Anchor anchor;
};

struct ScreenDrawing {
  std::vector<ScreenRect> rects;  // drawn first
  std::vector<ScreenLine> lines;  // then these
  std::vector<ScreenText> texts;  // then these
};

// 0xRRGGBB (the plots' colours) as the class view's.
Rgb rgb_of_hex(std::uint32_t hex);

}  // namespace preview
