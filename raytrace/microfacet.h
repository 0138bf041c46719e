// The GGX (Trowbridge–Reitz) microfacet distribution with height-correlated Smith
// masking, sampled through its visible normals (Heitz 2018) so grazing views waste no
// samples. Directions are in the shading frame: z is the normal.
#pragma once

#include "raytrace/math.h"

namespace walk::rt {

class GgxDistribution {
 public:
  explicit GgxDistribution(float alpha) : alpha_(std::max(alpha, 1e-3f)) {}

  float alpha() const { return alpha_; }
  float d(const Vec3f& h) const;  // normal distribution D(h)
  float lambda(const Vec3f& w) const;
  float g1(const Vec3f& w) const { return 1.0f / (1.0f + lambda(w)); }
  float g(const Vec3f& wo, const Vec3f& wi) const {
    return 1.0f / (1.0f + lambda(wo) + lambda(wi));
  }
  // Density of visible normals from wo: G1(wo) max(0, wo·h) D(h) / cos θo.
  float visible_pdf(const Vec3f& wo, const Vec3f& h) const;
  Vec3f sample_visible(const Vec3f& wo, const Vec2f& u) const;  // wo.z > 0

 private:
  float alpha_;
};

// Schlick's approximation to the Fresnel reflectance.
inline Color fresnel_schlick(const Color& f0, float cos_theta) {
  const float m = std::clamp(1.0f - cos_theta, 0.0f, 1.0f);
  const float m5 = (m * m) * (m * m) * m;
  return f0 + (Color(1.0f) - f0) * m5;
}

}  // namespace walk::rt
