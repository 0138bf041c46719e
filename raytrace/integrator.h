// Unidirectional path tracing: next-event estimation of every light at each bounce and
// BSDF sampling, combined by multiple importance sampling, with Russian roulette after a
// few bounces and a hard bounce limit.
//
// The paths of a batch of camera samples are traced together, bounce by bounce (a
// "wavefront"): all their rays of one bounce go to Embree in SIMD packets, then all their
// shadow rays, so Embree traverses the scene for 8 or 16 rays at once. Each path still
// draws its numbers from its own sampler, in the order it would alone: how samples are
// batched changes no path.
#pragma once

#include <cstdint>
#include <span>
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

  // The radiance arriving along each camera ray; samplers[i] belongs to camera_rays[i].
  // `first` may be empty (no auxiliary layers wanted).
  void radiance(std::span<const Ray> camera_rays, std::span<Sampler> samplers,
                std::span<Color> radiance, std::span<FirstHit> first, RayStats& stats) const;
  // One path alone (a batch of one).
  Color radiance(const Ray& camera_ray, Sampler& sampler, FirstHit* first, RayStats& stats) const;

 private:
  struct Path;
  struct Vertex;
  struct ShadowTest;
  // The hits of every path's next ray.
  void trace(std::span<const Path> paths, bool camera, RayStats& stats, std::vector<Ray>& rays,
             std::vector<std::optional<SurfaceHit>>& hits) const;
  // Emission where a path ends; the surfaces where it scatters.
  void shade(std::span<const Path> paths, std::span<const std::optional<SurfaceHit>> hits,
             int depth, std::span<Color> radiance, std::span<FirstHit> first,
             std::vector<Vertex>& vertices) const;
  // Next-event estimation: a sample of each light at each vertex, and its shadow ray.
  void sample_lights(std::span<const Vertex> vertices, std::span<Sampler> samplers,
                     std::vector<ShadowTest>& tests, std::vector<Ray>& shadow_rays) const;
  // The light whose shadow rays got through, weighted by each path's throughput.
  void add_unoccluded(std::span<const Vertex> vertices, std::span<const ShadowTest> tests,
                      std::span<const Ray> shadow_rays, RayStats& stats,
                      std::span<Color> radiance) const;
  // BSDF sampling and Russian roulette: the paths that go on.
  void scatter(std::span<const Vertex> vertices, int depth, std::span<Sampler> samplers,
               std::vector<Path>& next) const;

  const Scene& scene_;
  const Lights& lights_;
  IntegratorSettings settings_;
};

}  // namespace walk::rt
