// The live joint-angle plot beside the figure (key a): the curves of walk-solve --plot
// (solver/io/plot.h's angle_curves, on its states' bands, state_look), with degrees on the
// y axis, seconds on the x axis, a legend, and a playhead at the current frame that moves
// as the teacher steps. Pure: laid out in pixels as a walk::Drawing.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <utility>

#include "preview/text_wrap.h"
#include "solver/io/drawing.h"
#include "solver/model/timeline.h"

namespace preview {

// The legend stands right of the axes only while the curves keep this share of the panel's
// width, with the curves' names shortened ("θ R hip") before it gives up; then it lies over
// the curves' top in rows across the panel (at 640x480 a natural walk's ten names, right of
// the axes, left the curves 25 px).
inline constexpr double kMinCurvesShare = 0.4;

// The legend's shorter name of a curve: "θ right hip" is "θ R hip", "α stance leg to
// ground" is "α", "arm swing left" is "arm L".
std::string short_curve_label(std::string_view label);

struct AnglePlot {
  walk::Drawing drawing;
  double area_left = 0, area_right = 0, area_top = 0, area_bottom = 0;  // the plot's axes
  double playhead_x = 0;                           // the current frame's time on the x axis
  int curves = 0;                                  // how many curves (and legend rows) it draws
  bool short_labels = false, legend_over = false;  // how the legend made room (above)
};

// The times the plot shows: the whole walk, or for a walk longer than two steps and a
// quarter two steps' time around `now` (clamped at the walk's ends), as the camera follows.
std::pair<double, double> time_window(const walk::Timeline& timeline, double now);

// `rect`: the panel; `px`: its font size; `measure(text, px)` the drawn width of text.
AnglePlot angle_plot(const walk::Timeline& timeline, size_t frame, double rect_x, double rect_y,
                     double rect_width, double rect_height, double px,
                     const std::function<double(std::string_view, double)>& measure);

}  // namespace preview
