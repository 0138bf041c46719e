#include "raytrace/math.h"

namespace walk::rt {

namespace {
// sin and cos on [−π/4, π/4] (Cephes' sinf/cosf minimax polynomials, ~1 ulp): the
// samplers below reduce their angles to this range themselves, so no libm call and no
// general range reduction.
inline float sin_octant(float x) {
  const float z = x * x;
  return x + x * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
}
inline float cos_octant(float x) {
  const float z = x * x;
  return 1.0f - 0.5f * z +
         z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
}
}  // namespace

Vec2f cos_sin_2pi(float u) {
  // u − q/4 in [−1/8, 1/8]: an angle within π/4 of the quadrant q's axis.
  const int q = static_cast<int>(4.0f * u + 0.5f);  // u ≥ 0: truncation rounds
  const float a = (2.0f * kPiF) * (u - 0.25f * static_cast<float>(q));
  const float s = sin_octant(a), c = cos_octant(a);
  switch (q & 3) {
    case 0:
      return {c, s};
    case 1:
      return {-s, c};
    case 2:
      return {-c, -s};
    default:
      return {s, -c};
  }
}

Vec2f sample_concentric_disk(const Vec2f& u) {
  // Shirley–Chiu: squares map to discs without clumping at the centre.
  const Vec2f o = 2.0f * u - Vec2f(1.0f);
  if (o.x == 0.0f && o.y == 0.0f) return {0.0f, 0.0f};
  // θ = (π/4)(y/x) for the left and right quadrants, π/2 − (π/4)(x/y) for the others,
  // whose cos and sin are the sin and cos of (π/4)(x/y): every angle stays in ±π/4.
  if (std::abs(o.x) > std::abs(o.y)) {
    const float theta = (kPiF / 4.0f) * (o.y / o.x);
    return {o.x * cos_octant(theta), o.x * sin_octant(theta)};
  }
  const float theta = (kPiF / 4.0f) * (o.x / o.y);
  return {o.y * sin_octant(theta), o.y * cos_octant(theta)};
}

Vec3f sample_cosine_hemisphere(const Vec2f& u) {
  const Vec2f d = sample_concentric_disk(u);
  return {d.x, d.y, safe_sqrt(1.0f - d.x * d.x - d.y * d.y)};
}

Vec3f sample_uniform_sphere(const Vec2f& u) {
  const float z = 1.0f - 2.0f * u.x;
  const float r = safe_sqrt(1.0f - z * z);
  const Vec2f cs = cos_sin_2pi(u.y);
  return {r * cs.x, r * cs.y, z};
}

Vec3f sample_uniform_cone(const Vec2f& u, float cos_max) {
  const float cos_theta = 1.0f - u.x * (1.0f - cos_max);
  const float sin_theta = safe_sqrt(1.0f - cos_theta * cos_theta);
  const Vec2f cs = cos_sin_2pi(u.y);
  return {sin_theta * cs.x, sin_theta * cs.y, cos_theta};
}

}  // namespace walk::rt
