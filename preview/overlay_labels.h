// The words the IK overlay writes into the 3-D view (α by its fan, "target" over the IK
// target) and where they go on the screen, one clear of another. Pure, so tests can check
// what a label sits on; preview/gl/ik_overlay draws the fans and points they name.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "solver/model/timeline.h"

namespace preview {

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

// A label on the screen: its box centred at x, its middle at y (pixels, origin top-left).
struct PlacedLabel {
  std::string text;
  double x, y, width, height;
  bool target;
};

// Each label at its projected point (the target's a line above it), moved up by a label's
// height while it would overlap one placed before it. `measure(text, px)`: drawn width.
std::vector<PlacedLabel> place_labels(
    const std::vector<std::pair<SceneLabel, glm::dvec2>>& labels, double px,
    const std::function<double(std::string_view, double)>& measure);

}  // namespace preview
