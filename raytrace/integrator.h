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

#include "raytrace/lights.h"
#include "raytrace/sampler.h"
#include "raytrace/scene.h"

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
  float depth = 0.0f;  // distance along the ray; 0 where the ray escaped (a hit is > 0)
};

// Rays as the tracer hands them to Embree: every ray, in order, and the size of each group
// (one call of Scene::intersect or occluded), so the benchmark can replay the same packets.
struct RayLog {
  std::vector<Ray> rays;
  std::vector<uint32_t> groups;

  void add(std::span<const Ray> group) {
    rays.insert(rays.end(), group.begin(), group.end());
    groups.push_back(static_cast<uint32_t>(group.size()));
  }
  void append(const RayLog& other) {
    rays.insert(rays.end(), other.rays.begin(), other.rays.end());
    groups.insert(groups.end(), other.groups.begin(), other.groups.end());
  }
};

// Rays traced, by kind; optionally every ray itself, for the raw-Embree benchmark.
struct RayStats {
  uint64_t camera = 0, bounce = 0, shadow = 0;
  RayLog* intersect_log = nullptr;
  RayLog* occluded_log = nullptr;
  uint64_t total() const { return camera + bounce + shadow; }
};

// A path between bounces: the ray it follows next, and what it still carries.
struct PathState {
  int sample;  // index into the batch's camera samples
  Ray ray;
  Color throughput{1.0f};
  float bsdf_pdf = 0.0f;  // density of the BSDF sample that made `ray`; 0 for the camera ray
  // The sky density NEE used at the vertex `ray` left: MIS must weigh against that one.
  SkyDensity sky_density = SkyDensity::Radiance;
};

// A path at a surface it scatters from.
struct PathVertex {
  PathVertex(const PathState& path, const SurfaceHit& surface, const Bsdf& surface_bsdf)
      : sample(path.sample),
        throughput(path.throughput),
        hit(surface),
        bsdf(surface_bsdf),
        frame(surface.normal),
        wo(frame.to_local(-path.ray.direction)),
        time(path.ray.time),
        sky_density(sky_density_at(surface.normal)) {}

  int sample;
  Color throughput;  // as the path arrived
  SurfaceHit hit;
  Bsdf bsdf;
  ShadingFrame frame;
  Vec3f wo;  // towards where the path came from, in the shading frame
  float time;
  SkyDensity sky_density;  // which of the sky's densities NEE draws from here
};

// A light sample waiting for its shadow ray: what it adds if nothing is in the way.
struct ShadowTest {
  int vertex;
  Color contribution;  // f · L · cos θ · w_MIS / pdf, before the path's throughput
};

// The integrator's scratch space, kept by each thread from batch to batch so that
// tracing allocates nothing once it is warm.
struct PathWorkspace {
  std::vector<PathState> paths, next;
  std::vector<Ray> rays, shadow_rays;
  std::vector<std::optional<SurfaceHit>> hits;
  std::vector<PathVertex> vertices;
  std::vector<ShadowTest> tests;
  std::vector<uint8_t> blocked;
  std::vector<Color> direct;
  // A stage's 2-D draws and their points (points_2d), and the lobe choices.
  SampleSequence sequence = SampleSequence::Sobol;
  std::vector<Draw2D> draws;
  std::vector<Vec2f> points;
  std::vector<float> lobes;
};

class Integrator {
 public:
  Integrator(const Scene& scene, const Lights& lights, const IntegratorSettings& settings)
      : scene_(scene), lights_(lights), settings_(settings) {}

  // The radiance arriving along each camera ray; samplers[i] belongs to camera_rays[i].
  // `first` may be empty (no auxiliary layers wanted).
  void radiance(std::span<const Ray> camera_rays, std::span<Sampler> samplers,
                std::span<Color> radiance, std::span<FirstHit> first, RayStats& stats,
                PathWorkspace& workspace) const;
  // One path alone (a batch of one).
  Color radiance(const Ray& camera_ray, Sampler& sampler, FirstHit* first, RayStats& stats) const;

 private:
  // The hits of every path's next ray.
  void trace(bool camera, RayStats& stats, PathWorkspace& w) const;
  // Emission where a path ends; the surfaces where it scatters.
  void shade(int depth, std::span<Color> radiance, std::span<FirstHit> first,
             PathWorkspace& w) const;
  // Next-event estimation: a sample of each light at each vertex, and its shadow ray.
  void sample_lights(int depth, std::span<Sampler> samplers, PathWorkspace& w) const;
  // The light whose shadow rays got through, weighted by each path's throughput.
  void add_unoccluded(RayStats& stats, std::span<Color> radiance, PathWorkspace& w) const;
  // BSDF sampling and Russian roulette: the paths that go on.
  void scatter(int depth, std::span<Sampler> samplers, PathWorkspace& w) const;

  const Scene& scene_;
  const Lights& lights_;
  IntegratorSettings settings_;
};

}  // namespace walk::rt
