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

// What the plot and the class view's live plot lay out alike (preview/angle_plot.h):

// The degrees axis of `curves` over the walk: about `count` ticks 1, 2 or 5 × 10ᵏ apart,
// the range (which always holds 0) widened to whole ticks.
struct AngleAxis {
  double lo, hi;
  std::vector<double> ticks;
};
AngleAxis angle_axis(const Timeline& timeline, const std::vector<AngleCurve>& curves, int count);

// The axes in pixels: time t0 … t1 across left … right, degrees lo … hi up bottom … top.
struct PlotAxes {
  double left, right, top, bottom;
  double t0, t1, lo, hi;
  double x(double t) const { return left + (t - t0) / (t1 - t0) * (right - left); }
  double y(double v) const { return bottom - (v - lo) / (hi - lo) * (bottom - top); }
};

// Where each state's span lies in time (s): a rest, one frame, at its frame's time
// (from = to); any other state half a frame either side of its frames, so that
// neighbouring states' bands meet.
struct StateBand {
  StateKind state;
  double from, to;
};
std::vector<StateBand> state_bands(const Timeline& timeline);

// Tick positions for an axis over [lo, hi]: 1, 2 or 5 × 10ᵏ apart, about `count` of them.
std::vector<double> nice_ticks(double lo, double hi, int count);

}  // namespace walk
