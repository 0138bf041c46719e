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
  // Both at once, sharing the half vector, Fresnel and masking terms.
  Color eval_pdf(const Vec3f& wo, const Vec3f& wi, float* pdf) const;
  // `u_lobe` picks the coat or the base of a plastic (others ignore it).
  std::optional<BsdfSample> sample(const Vec3f& wo, float u_lobe, const Vec2f& u) const;
  // The same surface with its microfacets at least `min_alpha` rough. Paths that have
  // already bounced once use it (path regularisation, as Cycles' "filter glossy"): a
  // glossy joint reflecting the small sun onto the ground is a caustic that unidirectional
  // tracing finds only by luck, as fireflies; blurred, it is found every time.
  Bsdf regularized(float min_alpha) const;
  bool has_two_lobes() const { return kind_ == BsdfKind::Plastic; }
  // The colour a denoiser wants as "albedo": what the surface reflects at best.
  Color albedo() const { return color_; }

 private:
  float specular_probability(const Vec3f& wo) const;
  Color specular(const Vec3f& wo, const Vec3f& wi) const;

  BsdfKind kind_;
  Color color_;
  GgxDistribution ggx_;
  float f0_dielectric_;  // ((η − 1)/(η + 1))², the coat's reflectance at normal incidence
};

}  // namespace walk::rt
