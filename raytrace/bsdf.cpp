#include "bsdf.h"

namespace walk::rt {

Bsdf::Bsdf(BsdfKind kind, const Color& color, float roughness, float ior)
    : kind_(kind),
      color_(color),
      ggx_(std::max(roughness * roughness, 2e-3f)),
      f0_dielectric_(((ior - 1.0f) / (ior + 1.0f)) * ((ior - 1.0f) / (ior + 1.0f))) {}

Bsdf Bsdf::regularized(float min_alpha) const {
  Bsdf rougher = *this;
  if (kind_ != BsdfKind::Diffuse && ggx_.alpha() < min_alpha)
    rougher.ggx_ = GgxDistribution(min_alpha);
  return rougher;
}

Color Bsdf::specular(const Vec3f& wo, const Vec3f& wi) const {
  Vec3f h = wo + wi;
  if (h.x == 0.0f && h.y == 0.0f && h.z == 0.0f) return Color(0.0f);
  h = glm::normalize(h);
  const Color f0 = kind_ == BsdfKind::Metal ? color_ : Color(f0_dielectric_);
  const Color fresnel = fresnel_schlick(f0, glm::dot(wi, h));
  return fresnel * (ggx_.d(h) * ggx_.g(wo, wi) / (4.0f * wo.z * wi.z));
}

float Bsdf::specular_probability(const Vec3f& wo) const {
  switch (kind_) {
    case BsdfKind::Diffuse:
      return 0.0f;
    case BsdfKind::Metal:
      return 1.0f;
    case BsdfKind::Plastic: {
      // Sample the coat about as often as it reflects, but never starve either lobe.
      const float fs = fresnel_schlick(Color(f0_dielectric_), wo.z).r;
      const float fd = (1.0f - fs) * luminance(color_);
      return std::clamp(fs / std::max(fs + fd, 1e-6f), 0.1f, 0.9f);
    }
  }
  return 0.0f;
}

Color Bsdf::eval(const Vec3f& wo, const Vec3f& wi) const {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return Color(0.0f);
  switch (kind_) {
    case BsdfKind::Diffuse:
      return color_ * kInvPiF;
    case BsdfKind::Metal:
      return specular(wo, wi);
    case BsdfKind::Plastic: {
      // Light that enters the coat twice (in and out) is weighted by both transmissions.
      const float t_in = 1.0f - fresnel_schlick(Color(f0_dielectric_), wi.z).r;
      const float t_out = 1.0f - fresnel_schlick(Color(f0_dielectric_), wo.z).r;
      return specular(wo, wi) + color_ * (kInvPiF * t_in * t_out);
    }
  }
  return Color(0.0f);
}

float Bsdf::pdf(const Vec3f& wo, const Vec3f& wi) const {
  if (wo.z <= 0.0f || wi.z <= 0.0f) return 0.0f;
  const float p_spec = specular_probability(wo);
  float pdf = (1.0f - p_spec) * wi.z * kInvPiF;
  if (p_spec > 0.0f) {
    const Vec3f h = glm::normalize(wo + wi);
    pdf += p_spec * ggx_.visible_pdf(wo, h) / (4.0f * glm::dot(wo, h));
  }
  return pdf;
}

std::optional<BsdfSample> Bsdf::sample(const Vec3f& wo, float u_lobe, const Vec2f& u) const {
  if (wo.z <= 0.0f) return std::nullopt;
  Vec3f wi;
  if (u_lobe < specular_probability(wo)) {
    const Vec3f h = ggx_.sample_visible(wo, u);
    wi = 2.0f * glm::dot(wo, h) * h - wo;
  } else {
    wi = sample_cosine_hemisphere(u);
  }
  if (wi.z <= 0.0f) return std::nullopt;
  const float density = pdf(wo, wi);
  if (!(density > 0.0f)) return std::nullopt;
  return BsdfSample{wi, eval(wo, wi), density};
}

}  // namespace walk::rt
