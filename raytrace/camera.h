// The camera: a pinhole, or a thin lens when it has an aperture (depth of field focused
// at focus_distance), or orthographic (parallel rays, CameraDesc::ortho_height), and the framing
// that fits it to a walk: the eye backs off along a chosen view direction until every corner of the
// figure's box is inside the frame.
#pragma once

#include <array>
#include <limits>
#include <span>
#include <vector>

#include "raytrace/scene.h"
#include "raytrace/scene_desc.h"

namespace walk::rt {

class Camera {
 public:
  Camera(const CameraDesc& desc, int width, int height);
  // A ray through film position `film` (pixels, continuous, y down) and lens sample `lens`.
  // Inline: one per camera sample, and a Ray returned through memory and copied into the
  // caller's vector stalled on store forwarding.
  Ray generate(const Vec2f& film, const Vec2f& lens, float time) const {
    if (ortho_height_ > 0.0f) {
      Vec3f origin = eye_ + corner_ + film.x * per_x_ + film.y * per_y_;
      if (!travel_.empty()) origin += travel_at(time);
      return {origin, forward_, std::numeric_limits<float>::infinity(), time, spread_, footprint_};
    }
    // forward + sx right + sy up with sx = (2x/w − 1) tan_h, sy = (1 − 2y/h) tan_v, expanded.
    Vec3f direction = glm::normalize(corner_ + film.x * per_x_ + film.y * per_y_);
    Vec3f origin = eye_;
    if (aperture_ > 0.0f) {
      // Thin lens: every ray through the lens meets the pinhole ray on the focal plane.
      const float t_focus = focus_ / glm::dot(direction, forward_);
      const Vec3f focus_point = eye_ + t_focus * direction;
      const Vec2f disk = aperture_ * sample_concentric_disk(lens);
      origin = eye_ + disk.x * right_ + disk.y * up_;
      direction = glm::normalize(focus_point - origin);
    }
    // A translation moves the whole camera, lens and focal plane with it.
    if (!travel_.empty()) origin += travel_at(time);
    return {origin, direction, std::numeric_limits<float>::infinity(), time, spread_};
  }
  // A pinhole or an orthographic camera ignores its lens sample.
  bool has_lens() const { return aperture_ > 0.0f && ortho_height_ <= 0.0f; }
  // CameraDesc::travel at `time` in [0, 1], piecewise linear between its steps.
  Vec3f travel_at(float time) const;

 private:
  Vec3f eye_, forward_, right_, up_;
  float tan_half_v_, aspect_;
  float width_, height_;
  float aperture_, focus_;
  float ortho_height_;      // m; 0: perspective
  float spread_;            // one pixel's angular width (0 for an orthographic camera)
  float footprint_ = 0.0f;  // one pixel's width at the film (an orthographic camera's)
  // The unnormalised direction through film point (x, y) is corner_ + x·per_x_ + y·per_y_.
  Vec3f corner_, per_x_, per_y_;
  std::vector<Vec3f> travel_;
};

// Where to look from: azimuth about the vertical from +z (the walker's right side)
// towards +x (ahead), elevation above the horizon, both in degrees.
struct ViewAngles {
  float azimuth_degrees = 20.0f;
  float elevation_degrees = 12.0f;
};

// A camera looking at `target` from `view`, far enough back that every one of `points` is
// in the frame up to `margin` (1.15: each within 1/1.15 of the way from the middle to an
// edge).
CameraDesc frame_points(std::span<const Vec3f> points, const Vec3f& target, const ViewAngles& view,
                        float aspect, float vfov_degrees, float margin = 1.15f);

// frame_points on the centre of `box` and its eight corners, with the ground below it in
// view.
CameraDesc frame_box(const std::array<Vec3f, 2>& box, const ViewAngles& view, float aspect,
                     float vfov_degrees, float margin = 1.15f);

}  // namespace walk::rt
