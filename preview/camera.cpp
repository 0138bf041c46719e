#include "preview/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace preview {

namespace {
constexpr double kFieldOfView = 0.6;  // rad, vertical: a mild perspective, little distortion
constexpr double kMargin = 1.08;      // room around the walk
}  // namespace

const char* view_name(ViewMode mode) {
  return walk::name_of(kViewNames, mode);
}

void Camera::orbit(double dyaw, double dpitch) {
  yaw += dyaw;
  pitch = std::clamp(pitch + dpitch, -0.2, 1.5);  // never far under the ground
}

void Camera::zoom_by(double factor) {
  zoom = std::clamp(zoom * factor, 0.2, 8.0);
}

ViewMatrices view_matrices(const Camera& camera, const SceneBox& box, double aspect,
                           double ground_room) {
  const walk::Vec3 c = box.center();
  const glm::dvec3 center(c.x(), c.y(), c.z());
  const walk::Vec3 half = 0.5 * (box.max - box.min);
  const glm::dvec3 up(0, 1, 0);
  ViewMatrices m;
  if (camera.mode == ViewMode::Orbit) {
    const double radius = std::max(box.radius(), 0.1) * kMargin;
    const double distance = radius / std::tan(kFieldOfView / 2) / camera.zoom;
    const glm::dvec3 direction(std::cos(camera.pitch) * std::sin(camera.yaw),
                               std::sin(camera.pitch),
                               std::cos(camera.pitch) * std::cos(camera.yaw));
    m.view = glm::lookAt(center + distance * direction, center, up);
    m.projection = glm::perspective(kFieldOfView, aspect, distance * 0.05, distance + radius * 4);
    return m;
  }
  // Orthographic, like the seed's figures: x to the right in the side view, −z (the
  // walker's left, seen from the front) to the right in the front view.
  const bool side = camera.mode == ViewMode::Side;
  const double across = side ? half.x() : half.z();
  const double room = side ? std::clamp(ground_room, 0.0, 0.5) : 0.0;
  const double fitted = std::max(half.y() / (1 - room), across / aspect) * kMargin;
  const double half_height = fitted / camera.zoom;
  const double depth = box.radius() * 4 + 1;
  const glm::dvec3 direction = side ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
  // Unzoomed, the view looks at a point `room` half-heights under the box's centre, which
  // keeps room·height free under the box. Zoomed, the side view keeps the box's floor (the
  // ground the feet stand on, with the ruler and footprints under it) where it was on the
  // screen and grows the figure upward: centred on the box, four presses put the feet
  // under the window's edge.
  glm::dvec3 look_at = center - glm::dvec3(0, room * fitted, 0);
  if (side) {
    const double floor_from_bottom = (box.min.y() - (look_at.y - fitted)) / (2 * fitted);
    look_at.y = box.min.y() + half_height - 2 * floor_from_bottom * half_height;
  }
  m.view = glm::lookAt(look_at + depth * direction, look_at, up);
  m.projection = glm::ortho(-half_height * aspect, half_height * aspect, -half_height, half_height,
                            0.01, 2 * depth);
  return m;
}

glm::dvec2 project_to_pixel(const ViewMatrices& matrices, const Viewport& viewport,
                            int window_height, const walk::Vec3& point) {
  const glm::dvec3 p =
      glm::project(glm::dvec3(point.x(), point.y(), point.z()), matrices.view, matrices.projection,
                   glm::dvec4(viewport.x, viewport.y, viewport.width, viewport.height));
  return {p.x, window_height - p.y};
}

}  // namespace preview
