// The three surfaces a walk scene needs: diffuse (Lambert), rough plastic (a GGX
// dielectric coat over a diffuse base) and rough metal (GGX conductor, Schlick Fresnel).
// All work in the shading frame (z = normal) and are two-sided: callers flip the frame
// to the side the ray came from.
#pragma once

#include <optional>

#include "raytrace/math.h"
#include "raytrace/microfacet.h"

namespace walk::rt {

enum class BsdfKind { Diffuse, Plastic, Metal };

struct BsdfSample {
  Vec3f wi;
  Color f;    // BSDF value (without the cosine)
  float pdf;  // solid-angle density of wi
};

class Bsdf {
 public:
  // `color` is the diffuse albedo (diffuse, plastic) or the normal-incidence reflectance
  // F0 (metal); `roughness` is perceptual (α = roughness²).
  Bsdf(BsdfKind kind, const Color& color, float roughness, float ior = 1.5f);

  Color eval(const Vec3f& wo, const Vec3f& wi) const;
  float pdf(const Vec3f& wo, const Vec3f& wi) const;
  // Both at once, sharing the half vector, Fresnel and masking terms. Inline, as is
  // sample(): the integrator calls them for every light sample and bounce, and most
  // vertices are the diffuse ground, whose answer is a few multiplies; out of line, the
  // call and its result passed through memory cost more than that.
  Color eval_pdf(const Vec3f& wo, const Vec3f& wi, float* pdf) const {
    *pdf = 0.0f;
    if (wo.z <= 0.0f || wi.z <= 0.0f) return Color(0.0f);
    if (kind_ == BsdfKind::Diffuse) {
      *pdf = wi.z * kInvPiF;
      return color_ * kInvPiF;
    }
    return eval_pdf_glossy(wo, wi, pdf);
  }
  // `u_lobe` picks the coat or the base of a plastic (others ignore it). False: no sample
  // (`out` then holds nothing of use). Filled in place rather than returned as an optional:
  // an optional built in pieces and copied whole stalled on store forwarding (4 % of a
  // still's CPU).
  bool sample(const Vec3f& wo, float u_lobe, const Vec2f& u, BsdfSample& out) const {
    if (wo.z <= 0.0f) return false;
    out.wi =
        u_lobe < specular_probability(wo) ? sample_specular(wo, u) : sample_cosine_hemisphere(u);
    if (out.wi.z <= 0.0f) return false;
    out.f = eval_pdf(wo, out.wi, &out.pdf);
    return out.pdf > 0.0f;
  }
  // The same surface with its microfacets at least `min_alpha` rough. Paths that have
  // already bounced once use it (path regularisation, as Cycles' "filter glossy"): a
  // glossy joint reflecting the small sun onto the ground is a caustic that unidirectional
  // tracing finds only by luck, as fireflies; blurred, it is found every time.
  Bsdf regularized(float min_alpha) const {
    Bsdf rougher = *this;
    if (kind_ != BsdfKind::Diffuse && ggx_.alpha() < min_alpha)
      rougher.ggx_ = GgxDistribution(min_alpha);
    return rougher;
  }
  bool has_two_lobes() const { return kind_ == BsdfKind::Plastic; }
  // The colour a denoiser wants as "albedo": what the surface reflects at best.
  Color albedo() const { return color_; }

 private:
  float specular_probability(const Vec3f& wo) const {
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
  Color specular(const Vec3f& wo, const Vec3f& wi) const;
  // eval_pdf of the metal and the plastic (both above the surface).
  Color eval_pdf_glossy(const Vec3f& wo, const Vec3f& wi, float* pdf) const;
  // A direction mirrored about a visible microfacet normal.
  Vec3f sample_specular(const Vec3f& wo, const Vec2f& u) const;

  BsdfKind kind_;
  Color color_;
  GgxDistribution ggx_;
  float f0_dielectric_;  // ((η − 1)/(η + 1))², the coat's reflectance at normal incidence
};

}  // namespace walk::rt
