// The renderer's small vocabulary of vectors and colours: GLM floats (the solver works in
// Eigen doubles; raytrace/app/walk_scene.cpp converts once, at the edge), an orthonormal frame
// around a normal, and the few helpers every other file would otherwise write again.
#pragma once

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace walk::rt {

using Vec2f = glm::vec2;
using Vec3f = glm::vec3;
using Color = glm::vec3;  // linear RGB (Rec. 709 primaries)

inline constexpr float kPiF = 3.14159265358979323846f;
inline constexpr float kInvPiF = 1.0f / kPiF;

inline float luminance(const Color& c) {
  return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
}
inline float max_component(const Color& c) {
  return std::max(c.r, std::max(c.g, c.b));
}
inline float safe_sqrt(float x) {
  return std::sqrt(std::max(0.0f, x));
}
inline bool is_black(const Color& c) {
  return c.r <= 0.0f && c.g <= 0.0f && c.b <= 0.0f;
}

// An orthonormal basis with `n` as its z axis (Duff et al. 2017: branchless, no
// singularity), for taking directions into and out of a shading frame.
struct ShadingFrame {
  Vec3f s, t, n;

  explicit ShadingFrame(const Vec3f& normal) : n(normal) {
    const float sign = std::copysign(1.0f, n.z);
    const float a = -1.0f / (sign + n.z);
    const float b = n.x * n.y * a;
    s = {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
    t = {b, sign + n.y * n.y * a, -n.y};
  }
  Vec3f to_local(const Vec3f& v) const { return {glm::dot(v, s), glm::dot(v, t), glm::dot(v, n)}; }
  Vec3f to_world(const Vec3f& v) const { return v.x * s + v.y * t + v.z * n; }
};

// sin and cos on [−π/4, π/4] (Cephes' sinf/cosf minimax polynomials, ~1 ulp): the
// samplers below reduce their angles to this range themselves, so no libm call and no
// general range reduction. They are inline: every bounce and every sun sample takes one,
// and a call each, its result passed through memory, cost more than their few multiplies.
inline float sin_octant(float x) {
  const float z = x * x;
  return x + x * z * (-1.6666654611e-1f + z * (8.3321608736e-3f + z * -1.9515295891e-4f));
}
inline float cos_octant(float x) {
  const float z = x * x;
  return 1.0f - 0.5f * z +
         z * z * (4.166664568298827e-2f + z * (-1.388731625493765e-3f + z * 2.443315711809948e-5f));
}

// (cos 2πu, sin 2πu) for u in [0,1], without libm (a polynomial after an exact quadrant
// reduction; within a couple of ulps of std::cos/std::sin).
inline Vec2f cos_sin_2pi(float u) {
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

// Directions on spheres and discs from uniform numbers in [0,1)².
Vec3f sample_uniform_sphere(const Vec2f& u);  // pdf = 1 / 4π (no hot loop takes it)

// The unit disc, uniform in area.
inline Vec2f sample_concentric_disk(const Vec2f& u) {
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

// z-up, pdf = cos θ / π.
inline Vec3f sample_cosine_hemisphere(const Vec2f& u) {
  const Vec2f d = sample_concentric_disk(u);
  return {d.x, d.y, safe_sqrt(1.0f - d.x * d.x - d.y * d.y)};
}

// A direction within `cos_max` of +z, uniform in solid angle: pdf = 1 / (2π (1 − cos_max)).
inline Vec3f sample_uniform_cone(const Vec2f& u, float cos_max) {
  const float cos_theta = 1.0f - u.x * (1.0f - cos_max);
  const float sin_theta = safe_sqrt(1.0f - cos_theta * cos_theta);
  const Vec2f cs = cos_sin_2pi(u.y);
  return {sin_theta * cs.x, sin_theta * cs.y, cos_theta};
}

// The balance heuristic's cousin that pbrt uses: w = f² / (f² + g²).
inline float power_heuristic(float f_pdf, float g_pdf) {
  const float f2 = f_pdf * f_pdf, g2 = g_pdf * g_pdf;
  return f2 + g2 > 0.0f ? f2 / (f2 + g2) : 0.0f;
}

}  // namespace walk::rt
