#include "preview/overlay_labels.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "preview/hud_text.h"
#include "solver/model/pose.h"

namespace preview {

std::vector<SceneLabel> overlay_labels(const walk::Timeline& timeline, const walk::Frame& frame) {
  std::vector<SceneLabel> labels;
  const walk::Side side = alpha_side(frame);
  const walk::Vec3 foot =
      walk::at(frame.joints, side == walk::Side::Right ? walk::Joint::FootR : walk::Joint::FootL);
  const double radius = kAlphaFanRadius * timeline.spec.params.L;
  const walk::Vec2 mid = walk::down_rotated(walk::kPi / 2 + frame.alpha / 2) * radius * 1.25;
  labels.push_back({foot + walk::Vec3(mid.x(), mid.y(), 0),
                    fmt::format("\u03b1 {:.0f}\u00b0", walk::degrees(frame.alpha))});
  if (frame.state != walk::StateKind::Rest) {
    const walk::Joint hip =
        frame.swing == walk::Side::Right ? walk::Joint::HipR : walk::Joint::HipL;
    labels.push_back(
        {walk::lift_to_3d(frame.ik.target, walk::at(frame.joints, hip).z()), "target"});
  }
  return labels;
}

std::vector<PlacedLabel> place_labels(
    const std::vector<std::pair<SceneLabel, glm::dvec2>>& labels, double px,
    const std::function<double(std::string_view, double)>& measure) {
  std::vector<PlacedLabel> placed;
  const double size = 0.8 * px;
  for (const auto& [label, at] : labels) {
    // The target's label sits above its point, so the point itself stays visible.
    const bool target = label.text == "target";
    const double w = measure(label.text, size) + 0.5 * size, h = 1.15 * size;
    double y = target ? at.y - 1.2 * px : at.y;
    const double x = at.x;  // a lambda may not capture a structured binding (clang)
    const auto overlaps = [&](double cy) {
      return std::any_of(placed.begin(), placed.end(), [&](const PlacedLabel& r) {
        return std::abs(r.x - x) < 0.5 * (r.width + w) && std::abs(r.y - cy) < h;
      });
    };
    for (int tries = 0; tries < 8 && overlaps(y); ++tries) y -= h;
    placed.push_back({label.text, x, y, w, h, target});
  }
  return placed;
}

}  // namespace preview
