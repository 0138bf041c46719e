#include "raytrace/microfacet.h"

namespace walk::rt {

float GgxDistribution::d(const Vec3f& h) const {
  if (h.z <= 0.0f) return 0.0f;
  const float a2 = alpha_ * alpha_;
  const float cos2 = h.z * h.z;
  const float denom = cos2 * (a2 - 1.0f) + 1.0f;
  return a2 / (kPiF * denom * denom);
}

float GgxDistribution::lambda(const Vec3f& w) const {
  const float cos2 = w.z * w.z;
  if (cos2 <= 0.0f) return 1e30f;
  const float tan2 = std::max(0.0f, 1.0f - cos2) / cos2;
  return 0.5f * (std::sqrt(1.0f + alpha_ * alpha_ * tan2) - 1.0f);
}

float GgxDistribution::visible_pdf(const Vec3f& wo, const Vec3f& h) const {
  if (wo.z <= 0.0f) return 0.0f;
  return g1(wo) * std::max(0.0f, glm::dot(wo, h)) * d(h) / wo.z;
}

Vec3f GgxDistribution::sample_visible(const Vec3f& wo, const Vec2f& u) const {
  // Stretch the view to the unit-roughness configuration, sample the projected
  // hemisphere there, and unstretch the normal.
  const Vec3f v = glm::normalize(Vec3f(alpha_ * wo.x, alpha_ * wo.y, wo.z));
  const float len2 = v.x * v.x + v.y * v.y;
  const Vec3f t1 = len2 > 0.0f ? Vec3f(-v.y, v.x, 0.0f) / std::sqrt(len2) : Vec3f(1, 0, 0);
  const Vec3f t2 = glm::cross(v, t1);
  const float r = std::sqrt(u.x);
  const Vec2f cs = cos_sin_2pi(u.y);
  const float p1 = r * cs.x;
  float p2 = r * cs.y;
  const float s = 0.5f * (1.0f + v.z);
  p2 = (1.0f - s) * safe_sqrt(1.0f - p1 * p1) + s * p2;
  const Vec3f n = p1 * t1 + p2 * t2 + safe_sqrt(1.0f - p1 * p1 - p2 * p2) * v;
  return glm::normalize(Vec3f(alpha_ * n.x, alpha_ * n.y, std::max(1e-6f, n.z)));
}

}  // namespace walk::rt
