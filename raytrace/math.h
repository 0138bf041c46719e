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

// (cos 2πu, sin 2πu) for u in [0,1], without libm (a polynomial after an exact quadrant
// reduction; within a couple of ulps of std::cos/std::sin).
Vec2f cos_sin_2pi(float u);

// Directions on spheres and discs from uniform numbers in [0,1)².
Vec3f sample_cosine_hemisphere(const Vec2f& u);  // z-up, pdf = cos θ / π
Vec3f sample_uniform_sphere(const Vec2f& u);     // pdf = 1 / 4π
Vec2f sample_concentric_disk(const Vec2f& u);    // unit disc, uniform in area
// A direction within `cos_max` of +z, uniform in solid angle: pdf = 1 / (2π (1 − cos_max)).
Vec3f sample_uniform_cone(const Vec2f& u, float cos_max);

// The balance heuristic's cousin that pbrt uses: w = f² / (f² + g²).
inline float power_heuristic(float f_pdf, float g_pdf) {
  const float f2 = f_pdf * f_pdf, g2 = g_pdf * g_pdf;
  return f2 + g2 > 0.0f ? f2 / (f2 + g2) : 0.0f;
}

}  // namespace walk::rt
