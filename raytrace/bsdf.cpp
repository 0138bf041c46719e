#include "raytrace/bsdf.h"

namespace walk::rt {

Bsdf::Bsdf(BsdfKind kind, const Color& color, float roughness, float ior)
    : kind_(kind),
      color_(color),
      ggx_(std::max(roughness * roughness, 2e-3f)),
      f0_dielectric_(((ior - 1.0f) / (ior + 1.0f)) * ((ior - 1.0f) / (ior + 1.0f))) {}

Color Bsdf::specular(const Vec3f& wo, const Vec3f& wi) const {
  Vec3f h = wo + wi;
  if (h.x == 0.0f && h.y == 0.0f && h.z == 0.0f) return Color(0.0f);
  h = glm::normalize(h);
  const Color f0 = kind_ == BsdfKind::Metal ? color_ : Color(f0_dielectric_);
  const Color fresnel = fresnel_schlick(f0, glm::dot(wi, h));
  return fresnel * (ggx_.d(h) * ggx_.g(wo, wi) / (4.0f * wo.z * wi.z));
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

Color Bsdf::eval_pdf_glossy(const Vec3f& wo, const Vec3f& wi, float* pdf) const {
  // wo and wi are both above the surface, so h is too and wo·h = wi·h > 0.
  const Vec3f h = glm::normalize(wo + wi);
  const float d = ggx_.d(h);
  const float lambda_o = ggx_.lambda(wo);
  const float g = 1.0f / (1.0f + lambda_o + ggx_.lambda(wi));
  const float g1_o = 1.0f / (1.0f + lambda_o);
  const float wo_h = glm::dot(wo, h);
  // The visible-normal density over 4 wo·h: G1(wo) (wo·h) D(h) / (wo.z · 4 wo·h).
  const float spec_pdf = g1_o * wo_h * d / wo.z / (4.0f * wo_h);
  const float spec_scale = d * g / (4.0f * wo.z * wi.z);
  if (kind_ == BsdfKind::Metal) {
    *pdf = spec_pdf;
    return fresnel_schlick(color_, glm::dot(wi, h)) * spec_scale;
  }
  // Plastic: the coat's Fresnel at wo serves both the lobe choice and the transmission out.
  const Color f0(f0_dielectric_);
  const float fs = fresnel_schlick(f0, wo.z).r;
  const float fd = (1.0f - fs) * luminance(color_);
  const float p_spec = std::clamp(fs / std::max(fs + fd, 1e-6f), 0.1f, 0.9f);
  *pdf = (1.0f - p_spec) * wi.z * kInvPiF + p_spec * spec_pdf;
  const float t_in = 1.0f - fresnel_schlick(f0, wi.z).r;
  const float t_out = 1.0f - fs;
  return fresnel_schlick(f0, glm::dot(wi, h)) * spec_scale + color_ * (kInvPiF * t_in * t_out);
}

Vec3f Bsdf::sample_specular(const Vec3f& wo, const Vec2f& u) const {
  const Vec3f h = ggx_.sample_visible(wo, u);
  return 2.0f * glm::dot(wo, h) * h - wo;
}

}  // namespace walk::rt
