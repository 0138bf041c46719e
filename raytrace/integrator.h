// Unidirectional path tracing: next-event estimation of every light (one chosen per
// bounce) and BSDF sampling, combined by multiple importance sampling, with Russian
// roulette after a few bounces and a hard bounce limit.
#pragma once

#include <cstdint>
#include <vector>

#include "lights.h"
#include "sampler.h"
#include "scene.h"

namespace walk::rt {

struct IntegratorSettings {
  int max_depth = 8;       // bounces after the camera ray
  int roulette_depth = 3;  // Russian roulette from this bounce on
  LightStrategy strategy = LightStrategy::Mis;
  float clamp = 0.0f;  // >0: clamp each path's contribution (biased; off by default)
  // Glossy lobes after the first bounce are at least this rough (GGX α; 0 turns it off).
  // Biased like any regularisation, but it turns caustic fireflies into a soft glow.
  float regularize_alpha = 0.3f;
};

// What a camera sample saw first, for the EXR's auxiliary layers.
struct FirstHit {
  Color albedo{0.0f};
  Vec3f normal{0.0f};
  float depth = 0.0f;  // distance along the ray; 0 where the ray escaped
};

// Rays traced, by kind; optionally every ray itself, for the raw-Embree benchmark.
struct RayStats {
  uint64_t camera = 0, bounce = 0, shadow = 0;
  std::vector<Ray>* intersect_log = nullptr;
  std::vector<Ray>* occluded_log = nullptr;
  uint64_t total() const { return camera + bounce + shadow; }
};

class Integrator {
 public:
  Integrator(const Scene& scene, const Lights& lights, const IntegratorSettings& settings)
      : scene_(scene), lights_(lights), settings_(settings) {}

  Color radiance(const Ray& camera_ray, Sampler& sampler, FirstHit* first, RayStats& stats) const;

 private:
  std::optional<SurfaceHit> trace(const Ray& ray, RayStats& stats, bool camera) const;
  bool visible(const Ray& ray, RayStats& stats) const;
  Color light_contribution(const LightSample& ls, const SurfaceHit& hit, const Bsdf& bsdf,
                           const ShadingFrame& frame, const Vec3f& wo, float time,
                           RayStats& stats) const;
  Color sample_lights(const SurfaceHit& hit, const Bsdf& bsdf, const ShadingFrame& frame,
                      const Vec3f& wo, float time, Sampler& sampler, RayStats& stats) const;

  const Scene& scene_;
  const Lights& lights_;
  IntegratorSettings settings_;
};

}  // namespace walk::rt
