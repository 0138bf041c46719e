#include "raytrace/camera.h"

#include <algorithm>
#include <limits>

#include "raytrace/motion.h"

namespace walk::rt {

namespace {
Vec3f view_direction(const ViewAngles& view) {
  // From the target towards the eye.
  const float az = glm::radians(view.azimuth_degrees), el = glm::radians(view.elevation_degrees);
  return {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}
}  // namespace

Camera::Camera(const CameraDesc& desc, int width, int height)
    : eye_(desc.eye),
      forward_(glm::normalize(desc.target - desc.eye)),
      tan_half_v_(std::tan(glm::radians(desc.vfov_degrees) * 0.5f)),
      aspect_(static_cast<float>(width) / static_cast<float>(height)),
      width_(static_cast<float>(width)),
      height_(static_cast<float>(height)),
      aperture_(desc.aperture_radius),
      focus_(desc.focus_distance > 0.0f ? desc.focus_distance
                                        : glm::length(desc.target - desc.eye)),
      ortho_height_(desc.ortho_height),
      travel_(desc.travel) {
  right_ = glm::normalize(glm::cross(forward_, desc.up));
  up_ = glm::cross(right_, forward_);
  spread_ = 2.0f * tan_half_v_ / height_;
  const float tan_half_h = tan_half_v_ * aspect_;
  corner_ = forward_ - tan_half_h * right_ + tan_half_v_ * up_;
  per_x_ = (2.0f * tan_half_h / width_) * right_;
  per_y_ = (-2.0f * tan_half_v_ / height_) * up_;
  if (ortho_height_ > 0.0f) {
    // Parallel rays from a film of ortho_height × ortho_height·aspect around the eye.
    const float half_v = 0.5f * ortho_height_, half_h = half_v * aspect_;
    corner_ = -half_h * right_ + half_v * up_;
    per_x_ = (2.0f * half_h / width_) * right_;
    per_y_ = (-2.0f * half_v / height_) * up_;
    // The footprint does not grow with distance: one pixel's width everywhere.
    spread_ = 0.0f;
    footprint_ = ortho_height_ / height_;
  }
}

Vec3f Camera::travel_at(float time) const {
  if (travel_.empty()) return Vec3f(0.0f);
  if (travel_.size() == 1) return travel_.front();
  // Interpolated as the poses are (motion.h), so the camera keeps pace with the figure.
  const auto [i, f] = shutter_bracket(travel_.size(), time);
  return glm::mix(travel_[size_t(i)], travel_[size_t(i) + 1], f);
}

CameraDesc frame_points(std::span<const Vec3f> points, const Vec3f& target, const ViewAngles& view,
                        float aspect, float vfov_degrees, float margin) {
  const Vec3f back = view_direction(view);
  const Vec3f forward = -back;
  const Vec3f right = glm::normalize(glm::cross(forward, Vec3f(0.0f, 1.0f, 0.0f)));
  const Vec3f up = glm::cross(right, forward);
  const float tan_v = std::tan(glm::radians(vfov_degrees) * 0.5f) / margin;
  const float tan_h = tan_v * aspect;
  float distance = 0.0f;
  for (const Vec3f& p : points) {
    const Vec3f q = p - target;
    // The point at depth d + q·f must satisfy |q·r| ≤ (d + q·f) tan_h, likewise for up.
    const float depth = glm::dot(q, forward);
    distance = std::max(distance, std::abs(glm::dot(q, right)) / tan_h - depth);
    distance = std::max(distance, std::abs(glm::dot(q, up)) / tan_v - depth);
  }
  CameraDesc camera;
  camera.target = target;
  camera.eye = target + back * std::max(distance, 0.1f);
  camera.vfov_degrees = vfov_degrees;
  return camera;
}

CameraDesc frame_box(const std::array<Vec3f, 2>& box, const ViewAngles& view, float aspect,
                     float vfov_degrees, float margin) {
  std::array<Vec3f, 8> corners;
  for (int c = 0; c < 8; ++c) {
    corners[size_t(c)] = {box[c & 1].x, box[(c >> 1) & 1].y, box[(c >> 2) & 1].z};
  }
  return frame_points(corners, 0.5f * (box[0] + box[1]), view, aspect, vfov_degrees, margin);
}

}  // namespace walk::rt
