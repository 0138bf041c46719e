#include "math.h"

namespace walk::rt {

Vec2f sample_concentric_disk(const Vec2f& u) {
  // Shirley–Chiu: squares map to discs without clumping at the centre.
  const Vec2f o = 2.0f * u - Vec2f(1.0f);
  if (o.x == 0.0f && o.y == 0.0f) return {0.0f, 0.0f};
  float r, theta;
  if (std::abs(o.x) > std::abs(o.y)) {
    r = o.x;
    theta = (kPiF / 4.0f) * (o.y / o.x);
  } else {
    r = o.y;
    theta = kPiF / 2.0f - (kPiF / 4.0f) * (o.x / o.y);
  }
  return {r * std::cos(theta), r * std::sin(theta)};
}

Vec3f sample_cosine_hemisphere(const Vec2f& u) {
  const Vec2f d = sample_concentric_disk(u);
  return {d.x, d.y, safe_sqrt(1.0f - d.x * d.x - d.y * d.y)};
}

Vec3f sample_uniform_sphere(const Vec2f& u) {
  const float z = 1.0f - 2.0f * u.x;
  const float r = safe_sqrt(1.0f - z * z);
  const float phi = 2.0f * kPiF * u.y;
  return {r * std::cos(phi), r * std::sin(phi), z};
}

Vec3f sample_uniform_cone(const Vec2f& u, float cos_max) {
  const float cos_theta = 1.0f - u.x * (1.0f - cos_max);
  const float sin_theta = safe_sqrt(1.0f - cos_theta * cos_theta);
  const float phi = 2.0f * kPiF * u.y;
  return {sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta};
}

}  // namespace walk::rt
