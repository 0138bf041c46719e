// The words the IK overlay writes into the 3-D view (α by its fan, "target" over the IK
// target) and where they go on the screen, one clear of another and of the figure. Pure, so
// tests can check what a label sits on; preview/gl/ik_overlay draws the fans and points they
// name.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "solver/model/shapes.h"
#include "solver/model/timeline.h"

namespace preview {

// The target's square as the overlay draws it (its side in pixels, glPointSize).
inline constexpr double kTargetPointPx = 16;

// The α fan's radius and the knee range's, in leg lengths L.
inline constexpr double kAlphaFanRadius = 0.55;
inline constexpr double kKneeFanRadius = 0.45;

// A few words to be written next to a point of the scene.
struct SceneLabel {
  walk::Vec3 at;
  std::string text;
};

// The frame's labels in the order they claim their place: α first, beside its fan at the
// support foot, then the target's (not at rest), which stays above its point whatever its
// height. The other way round, α's label gave way upwards onto the knee's fan and read as
// the knee's angle.
std::vector<SceneLabel> overlay_labels(const walk::Timeline& timeline, const walk::Frame& frame);

// The figure as a view draws it, in pixels (origin top-left): each sphere and capsule of
// its Shapes as a segment swept by a disc (a sphere's segment is a point).
struct PixelCapsule {
  glm::dvec2 a, b;
  double radius;
};
using ToPixel = std::function<glm::dvec2(const walk::Vec3&)>;
std::vector<PixelCapsule> figure_on_screen(const walk::Shapes& shapes, const ToPixel& to_pixel);

// The least distance from the rectangle [x0, x1] × [y0, y1] to the segment a–b (0 where they
// meet).
double rect_segment_distance(double x0, double y0, double x1, double y1, glm::dvec2 a,
                             glm::dvec2 b);

// A label on the screen: its box centred at x, its middle at y (pixels, origin top-left).
// Moved off the figure, a leader line joins its box to `anchor`, the point it names.
struct PlacedLabel {
  std::string text;
  double x, y, width, height;
  bool target;
  glm::dvec2 anchor;
  bool leader = false;
};

// The pixels a view's labels must stay inside (its viewport, origin top-left), and how long
// a leader line may be: further from its point, a label no longer reads as naming it (in the
// front view, where the figure fills the view, the leaders crossed all of it).
struct LabelArea {
  double x0, y0, x1, y1;
  double longest_leader;
};

// Each label at its projected point (the target's a line above it), moved up by a label's
// height while it would overlap one placed before it, where it covers none of the figure.
// Where it would (a figure drawn ~60 px tall is mostly legs under its labels), it goes beside
// the figure's bounding box instead, on the side of its point first, with a leader line to
// it; where no place in the view is clear of the figure within a leader's reach, it is left
// out (the HUD has the numbers). `size` is the labels' font size, `measure(text, size)` the drawn
// width.
std::vector<PlacedLabel> place_labels(
    const std::vector<std::pair<SceneLabel, glm::dvec2>>& labels, double size,
    const std::function<double(std::string_view, double)>& measure,
    const std::vector<PixelCapsule>& figure, const LabelArea& area);

}  // namespace preview
