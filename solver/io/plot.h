// The joint-angle plot of a walk (walk-solve --plot): θ and ζ of both legs, the arm swing,
// and α against time, each state's span shaded and labelled, with axes, ticks, a legend
// and a title. The layout is computed once as a Drawing of rectangles, polylines and
// texts in pixel coordinates (y down); to_svg() writes it as SVG, and plot_png.h renders
// that SVG text as the PNG, so the two files are one drawing.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "solver/io/drawing.h"
#include "solver/io/svg_writer.h"
#include "solver/model/timeline.h"

namespace walk {

// The plot as a Drawing: its fills, then its strokes, then its texts, spelt as kPlotSpelling.
Drawing plot_scene(const Timeline& timeline, int width = 1400, int height = 660);

// The plot's curves, as its legend names and draws them: θ and ζ of both legs, the arms, α,
// and for a natural walk the ankles and the trunk (the angles of its CSV). The class view's
// live plot draws these same curves.
struct AngleCurve {
  const char* label;
  Rgb colour;
  double width;
  Dashes dash;
  std::function<double(const Frame&)> degrees_at;
};
std::vector<AngleCurve> angle_curves(FigureKind figure, Gait gait);

// How a state's span is shaded behind the curves, and the ink of its label.
struct StateLook {
  Rgb fill, ink;
  const char* label;
};
StateLook state_look(StateKind state);

// Tick positions for an axis over [lo, hi]: 1, 2 or 5 × 10ᵏ apart, about `count` of them.
std::vector<double> nice_ticks(double lo, double hi, int count);

}  // namespace walk
