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

std::vector<PixelCapsule> figure_on_screen(const walk::Shapes& shapes, const ToPixel& to_pixel) {
  // A radius on the screen: the longest of its three axes' projections (exact in the side
  // and front views, which see one axis end on; a little generous in the orbit view).
  const auto radius_px = [&](const walk::Vec3& centre, double radius, glm::dvec2 at) {
    double most = 0;
    for (int k = 0; k < 3; ++k) {
      most = std::max(most, glm::length(to_pixel(centre + walk::Vec3::Unit(k) * radius) - at));
    }
    return most;
  };
  std::vector<PixelCapsule> figure;
  for (const walk::Sphere& sphere : shapes.spheres) {
    const glm::dvec2 at = to_pixel(sphere.center);
    figure.push_back({at, at, radius_px(sphere.center, sphere.radius, at)});
  }
  for (const walk::Capsule& capsule : shapes.capsules) {
    const glm::dvec2 a = to_pixel(capsule.a), b = to_pixel(capsule.b);
    figure.push_back({a, b,
                      std::max(radius_px(capsule.a, capsule.radius, a),
                               radius_px(capsule.b, capsule.radius, b))});
  }
  return figure;
}

namespace {

double point_rect_distance(glm::dvec2 p, double x0, double y0, double x1, double y1) {
  const double dx = std::max({x0 - p.x, 0.0, p.x - x1});
  const double dy = std::max({y0 - p.y, 0.0, p.y - y1});
  return std::hypot(dx, dy);
}

double point_segment_distance(glm::dvec2 p, glm::dvec2 a, glm::dvec2 b) {
  const glm::dvec2 ab = b - a;
  const double length2 = glm::dot(ab, ab);
  const double t = length2 > 0 ? std::clamp(glm::dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// Whether the segment a–b passes through the rectangle (Liang and Barsky's clipping).
bool segment_meets_rect(glm::dvec2 a, glm::dvec2 b, double x0, double y0, double x1, double y1) {
  const glm::dvec2 d = b - a;
  double t0 = 0, t1 = 1;
  for (const auto& [p, q] : {std::pair{-d.x, a.x - x0}, std::pair{d.x, x1 - a.x},
                             std::pair{-d.y, a.y - y0}, std::pair{d.y, y1 - a.y}}) {
    if (p == 0) {
      if (q < 0) return false;  // parallel to this edge and outside it
      continue;
    }
    const double r = q / p;
    if (p < 0) t0 = std::max(t0, r);
    if (p > 0) t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

double rect_segment_distance(double x0, double y0, double x1, double y1, glm::dvec2 a,
                             glm::dvec2 b) {
  if (segment_meets_rect(a, b, x0, y0, x1, y1)) return 0;
  // Apart, two convex shapes are nearest at a corner of one of them.
  double least =
      std::min(point_rect_distance(a, x0, y0, x1, y1), point_rect_distance(b, x0, y0, x1, y1));
  for (const glm::dvec2 corner :
       {glm::dvec2{x0, y0}, glm::dvec2{x1, y0}, glm::dvec2{x0, y1}, glm::dvec2{x1, y1}}) {
    least = std::min(least, point_segment_distance(corner, a, b));
  }
  return least;
}

std::vector<PlacedLabel> place_labels(
    const std::vector<std::pair<SceneLabel, glm::dvec2>>& labels, double size,
    const std::function<double(std::string_view, double)>& measure,
    const std::vector<PixelCapsule>& figure, const LabelArea& area) {
  const double air = 0.15 * size;                         // between a label's box and the figure
  double left = area.x1, right = area.x0, top = area.y1;  // the figure's box
  for (const PixelCapsule& c : figure) {
    left = std::min({left, c.a.x - c.radius, c.b.x - c.radius});
    right = std::max({right, c.a.x + c.radius, c.b.x + c.radius});
    top = std::min({top, c.a.y - c.radius, c.b.y - c.radius});
  }
  std::vector<PlacedLabel> placed;
  for (const auto& [label, at] : labels) {
    // The target's label sits above its point, so the point itself stays visible.
    const bool target = label.text == "target";
    const double w = measure(label.text, size) + 0.5 * size, h = 1.15 * size;
    const glm::dvec2 anchor = at;  // a lambda may not capture a structured binding (clang)
    const auto on_a_label = [&](double x, double y) {
      return std::any_of(placed.begin(), placed.end(), [&](const PlacedLabel& r) {
        return std::abs(r.x - x) < 0.5 * (r.width + w) && std::abs(r.y - y) < 0.5 * (r.height + h);
      });
    };
    const auto clear = [&](double x, double y) {
      const double x0 = x - w / 2, x1 = x + w / 2, y0 = y - h / 2, y1 = y + h / 2;
      if (x0 < area.x0 || x1 > area.x1 || y0 < area.y0 || y1 > area.y1) return false;
      if (point_rect_distance(anchor, x0, y0, x1, y1) > area.longest_leader) return false;
      if (on_a_label(x, y)) return false;
      return std::none_of(figure.begin(), figure.end(), [&](const PixelCapsule& c) {
        return rect_segment_distance(x0 - air, y0 - air, x1 + air, y1 + air, c.a, c.b) < c.radius;
      });
    };
    const double x = at.x;
    double y = target ? at.y - 1.5 * size : at.y;
    for (int tries = 0; tries < 8 && on_a_label(x, y); ++tries) y -= h;
    if (clear(x, y)) {
      placed.push_back({label.text, x, y, w, h, target, at});
      continue;
    }
    // Beside the figure's box on the point's side (its leader does not cross the figure),
    // level with the point first, then a row higher or lower at a time; then on the other
    // side; then above the figure.
    const double beside_right = right + air + w / 2, beside_left = left - air - w / 2;
    const bool right_first = at.x >= 0.5 * (left + right);
    std::vector<glm::dvec2> places;
    for (const double beside :
         {right_first ? beside_right : beside_left, right_first ? beside_left : beside_right}) {
      for (int k = 0; k <= 12; ++k) {
        const double dy = (k % 2 == 1 ? -1.0 : 1.0) * ((k + 1) / 2) * h;
        places.push_back({beside, at.y + dy});
      }
    }
    for (const double dx : {0.0, -w, w}) places.push_back({at.x + dx, top - air - h / 2});
    const auto free = std::find_if(places.begin(), places.end(),
                                   [&](const glm::dvec2& p) { return clear(p.x, p.y); });
    if (free != places.end())
      placed.push_back({label.text, free->x, free->y, w, h, target, at, true});
  }
  return placed;
}

}  // namespace preview
