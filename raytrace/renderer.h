// The render loop: passes of samples over the image in parallel (TBB), each pixel
// accumulating its own samples; a fixed sample count or a time budget; adaptive sampling
// that retires pixels whose noise is below a target (adaptive.h); cancellation between
// units of work (about 1024 camera samples of pixels in 16×16-tile order).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "raytrace/camera.h"
#include "raytrace/image.h"
#include "raytrace/integrator.h"

namespace walk::rt {

// Bumped whenever a change makes the same scene and settings render other pixels (2: the
// adaptive sampler's half-buffer rule; 3: the sky sampled ∝ radiance × cos on the ground;
// 4: adaptive sampling stops below the image's error at the cap; 5: the sun's disc
// through the concentric map, its first draw and the BSDF's lobe choice stratified with
// the draw before them),
// so frames rendered before are not kept by --resume.
inline constexpr int kRendererRevision = 5;

struct RenderSettings {
  int width = 640, height = 360;
  int spp = 64;              // samples per pixel (a cap when adaptive or time-budgeted)
  double time_budget = 0.0;  // s; > 0: keep adding passes while the budget lasts
  uint32_t seed = 1;
  int threads = 0;  // 0: every core
  // > 0: a pixel stops once the RMS relative standard error of the 3×3 window around it,
  // estimated from its half-buffers and weighted as the display sees it (adaptive.h), is
  // below this; checked at 2^k samples.
  float noise_target = 0.0f;
  int min_spp = 8;  // adaptive sampling never stops a pixel before this
  IntegratorSettings integrator;
  SampleSequence sequence = SampleSequence::Sobol;
  bool record_rays = false;  // keep every ray (the benchmark re-traces them)
};

struct RenderResult {
  Image image;
  int spp = 0;  // the most samples any pixel took
  double seconds = 0.0;
  bool partial = false;  // cancelled before the last pass finished
  RayStats rays;         // counts (logs below when recorded)
  RayLog intersect_rays, occluded_rays;
  uint64_t camera_samples = 0;
};

// Called now and then with the fraction done (0…1), from the calling thread's arena.
using ProgressCallback = std::function<void(double)>;

RenderResult render(const Scene& scene, const Lights& lights, const Camera& camera,
                    const RenderSettings& settings, const std::atomic<bool>* cancel = nullptr,
                    const ProgressCallback& progress = {});

}  // namespace walk::rt

namespace walk::rt {

// The lights of a scene description (its sky, sun and area lights).
Lights make_lights(const SceneDesc& desc);

// Builds Embree's scene, the lights and the camera of `desc`, and renders it.
RenderResult render_scene(const EmbreeDevice& device, const SceneDesc& desc,
                          const RenderSettings& settings, const std::atomic<bool>* cancel = nullptr,
                          const ProgressCallback& progress = {});

}  // namespace walk::rt
