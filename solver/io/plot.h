// The joint-angle plot of a walk (walk-solve --plot): θ and ζ of both legs, the arm swing,
// and α against time, each state's span shaded and labelled, with axes, ticks, a legend
// and a title. The layout is computed once as a PlotScene of rectangles, polylines and
// texts in pixel coordinates (y down); to_svg() writes it as SVG, and plot_png.h renders
// that SVG text as the PNG, so the two files are one drawing.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "solver/model/timeline.h"

namespace walk {

using Rgb = std::uint32_t;  // 0xRRGGBB

struct PlotRect {
  double x, y, w, h;
  Rgb fill;
};

struct PlotLine {
  std::vector<Vec2> points;
  Rgb colour;
  double width = 1.0;
  std::vector<double> dash;  // on, off, on, off … in pixels; empty: solid
};

enum class TextAnchor { Start, Middle, End };

struct PlotText {
  Vec2 at;  // the baseline's anchor point
  std::string text;
  double size = 14.0;  // pixels
  Rgb colour = 0x222222;
  TextAnchor anchor = TextAnchor::Start;
  bool bold = false;
};

// Drawn in this order: rectangles, then lines, then texts.
struct PlotScene {
  int width = 0, height = 0;
  Rgb background = 0xffffff;
  std::vector<PlotRect> rects;
  std::vector<PlotLine> lines;
  std::vector<PlotText> texts;
};

PlotScene plot_scene(const Timeline& timeline, int width = 1400, int height = 660);

// The plot's curves, as its legend names and draws them: θ and ζ of both legs, the arms, α,
// and for a natural walk the ankles and the trunk (the angles of its CSV). The class view's
// live plot draws these same curves.
struct AngleCurve {
  const char* label;
  Rgb colour;
  double width;
  std::vector<double> dash;  // as PlotLine's
  std::function<double(const Frame&)> degrees_at;
};
std::vector<AngleCurve> angle_curves(FigureKind figure, Gait gait);

// How a state's span is shaded behind the curves, and the ink of its label.
struct StateLook {
  Rgb fill, ink;
  const char* label;
};
StateLook state_look(StateKind state);
std::string to_svg(const PlotScene& scene);

// Tick positions for an axis over [lo, hi]: 1, 2 or 5 × 10ᵏ apart, about `count` of them.
std::vector<double> nice_ticks(double lo, double hi, int count);

}  // namespace walk
