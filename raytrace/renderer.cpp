#include "raytrace/renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <limits>
#include <mutex>

#include "raytrace/adaptive.h"
#include "raytrace/filter.h"
#include "raytrace/huge_page_allocator.h"

namespace walk::rt {

namespace {

constexpr int kTileSize = 16;

struct PixelSums {
  glm::dvec3 color{0.0};
  glm::dvec3 albedo{0.0}, normal{0.0};
  double depth = 0.0;  // summed over the samples whose camera ray hit something
  int samples = 0, depth_samples = 0;
};

// What adaptive sampling keeps beside the sums: each pixel's half-buffers, and whether it
// has stopped (decided between passes, from whole passes only, so for any tiling).
struct AdaptiveState {
  PixelBuffer<HalfBuffers> halves;
  PixelBuffer<unsigned char> converged;
  PixelBuffer<double> errors, window;  // scratch for update_converged

  explicit AdaptiveState(size_t pixels)
      : halves(pixels), converged(pixels, 0), errors(pixels), window(pixels) {}
};

// The pixels in tile order: 16×16 tiles row by row, each tile's pixels row by row, so
// that neighbouring camera samples (and their rays) stay together in a batch.
std::vector<uint32_t> tile_order(int width, int height) {
  std::vector<uint32_t> order;
  order.reserve(size_t(width) * height);
  for (int ty = 0; ty < height; ty += kTileSize) {
    for (int tx = 0; tx < width; tx += kTileSize) {
      for (int y = ty; y < std::min(ty + kTileSize, height); ++y) {
        for (int x = tx; x < std::min(tx + kTileSize, width); ++x) {
          order.push_back(static_cast<uint32_t>(size_t(y) * width + x));
        }
      }
    }
  }
  return order;
}

// A pass's work, cut into units of about kUnitSamples camera samples over the pixels still
// sampling (in tile order), so every unit costs about the same however many pixels
// adaptive sampling has stopped. Whole 16×16 tiles were uneven once most pixels had
// stopped: the one tile left with the figure's edge ran alone at the end of a pass while
// the other thread waited.
constexpr size_t kUnitSamples = 1024;

struct WorkUnit {
  size_t begin, end;  // into the pass's pixel list
};

std::vector<WorkUnit> make_units(size_t pixels, int pass) {
  const size_t per_unit = std::max<size_t>(1, kUnitSamples / static_cast<size_t>(pass));
  std::vector<WorkUnit> units;
  for (size_t b = 0; b < pixels; b += per_unit)
    units.push_back({b, std::min(pixels, b + per_unit)});
  return units;
}

// The passes' sample counts: 1, 1, 2, 4, … so early passes show the whole image soon
// and later passes amortise their scheduling. Adaptive sampling decides between passes,
// so at 16, 32, 64… samples: where the Sobol' points are whole nets (a pixel stopped at
// 40 would be no better than at 32) and its half-buffers have just been compared.
int next_pass_size(int done, int cap) {
  return std::min(std::max(1, done), cap - done);
}

// One camera sample: sample `index` of pixel (x, y).
struct SampleSlot {
  int x, y, index;
};

// What a thread keeps from unit to unit: the camera samples of a batch, their paths.
struct PassWorkspace {
  std::vector<SampleSlot> slots;
  std::vector<Sampler> samplers;
  std::vector<Draw2D> draws;
  std::vector<Vec2f> offsets;
  std::vector<Ray> rays;
  std::vector<Color> colors;
  std::vector<FirstHit> firsts;
  PathWorkspace paths;
};

class PassRenderer {
 public:
  PassRenderer(const Scene& scene, const Lights& lights, const Camera& camera,
               const RenderSettings& settings, PixelBuffer<PixelSums>& pixels,
               AdaptiveState& adaptive)
      : integrator_(scene, lights, settings.integrator),
        camera_(camera),
        blurred_(scene.desc().blurred()),
        settings_(settings),
        pixels_(pixels),
        adaptive_(adaptive) {}

  void render(std::span<const uint32_t> pixels, int first_sample, int end_sample, RayStats& stats,
              PassWorkspace& w) const {
    // The unit's camera samples, pixel by pixel (a pixel adds its samples in index order,
    // as the determinism of its sums requires), traced kBatch at a time.
    std::vector<SampleSlot>& slots = w.slots;
    slots.clear();
    for (const uint32_t pixel : pixels) {
      const int x = static_cast<int>(pixel % static_cast<uint32_t>(settings_.width));
      const int y = static_cast<int>(pixel / static_cast<uint32_t>(settings_.width));
      for (int s = first_sample; s < end_sample; ++s) slots.push_back({x, y, s});
    }
    for (size_t b = 0; b < slots.size(); b += kBatch) {
      add_samples(std::span(slots).subspan(b, std::min(kBatch, slots.size() - b)), stats, w);
    }
  }

 private:
  // Enough paths that a bounce's rays fill Embree's packets, few enough to stay in cache.
  static constexpr size_t kBatch = 256;

  void add_samples(std::span<const SampleSlot> slots, RayStats& stats, PassWorkspace& w) const {
    std::vector<Sampler>& samplers = w.samplers;
    std::vector<Ray>& rays = w.rays;
    samplers.clear();
    rays.clear();
    w.draws.clear();
    for (const SampleSlot& slot : slots) {
      const uint64_t pixel = uint64_t(slot.y) * uint64_t(settings_.width) + uint64_t(slot.x);
      w.draws.push_back(samplers
                            .emplace_back(settings_.seed, pixel, static_cast<uint32_t>(slot.index),
                                          settings_.sequence)
                            .draw_2d());
    }
    w.offsets.resize(slots.size());
    points_2d(w.draws, settings_.sequence, w.offsets);  // the filter's draws, all at once
    for (size_t i = 0; i < slots.size(); ++i) {
      const SampleSlot& slot = slots[i];
      Sampler& sampler = samplers[i];
      const Vec2f offset = filter_.sample(w.offsets[i]);
      const Vec2f film{static_cast<float>(slot.x) + 0.5f + offset.x,
                       static_cast<float>(slot.y) + 0.5f + offset.y};
      // Draw only what this camera and scene use: every draw costs a scrambled point.
      const Vec2f lens = camera_.has_lens() ? sampler.next_2d() : Vec2f(0.5f);
      const float time = blurred_ ? sampler.next_1d() : 0.5f;
      rays.push_back(camera_.generate(film, lens, time));
    }
    std::vector<Color>& colors = w.colors;
    std::vector<FirstHit>& firsts = w.firsts;
    colors.resize(slots.size());
    firsts.assign(slots.size(), FirstHit{});
    integrator_.radiance(rays, samplers, colors, firsts, stats, w.paths);
    for (size_t i = 0; i < slots.size(); ++i) {
      const size_t pixel = size_t(slots[i].y) * settings_.width + slots[i].x;
      PixelSums& p = pixels_[pixel];
      Color c = colors[i];
      if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b)) c = Color(0.0f);
      p.color += glm::dvec3(c);
      if (!adaptive_.halves.empty()) adaptive_.halves[pixel].add(luminance(c));
      p.albedo += glm::dvec3(firsts[i].albedo);
      p.normal += glm::dvec3(firsts[i].normal);
      if (firsts[i].depth > 0.0f) {
        p.depth += firsts[i].depth;
        ++p.depth_samples;
      }
      ++p.samples;
    }
  }

  Integrator integrator_;
  const Camera& camera_;
  bool blurred_;  // the scene moves over the shutter: each sample draws its time
  const RenderSettings& settings_;
  PixelBuffer<PixelSums>& pixels_;
  AdaptiveState& adaptive_;
  GaussianFilter filter_;
};

Image resolve(const PixelBuffer<PixelSums>& pixels, int width, int height) {
  Image image(width, height);
  for (size_t i = 0; i < pixels.size(); ++i) {
    const PixelSums& p = pixels[i];
    image.samples[i] = p.samples;
    if (p.samples == 0) continue;
    const double inv = 1.0 / p.samples;
    image.color[i] = Color(p.color * inv);
    image.albedo[i] = Color(p.albedo * inv);
    const glm::dvec3 n = p.normal * inv;
    image.normal[i] = glm::length(n) > 0.0 ? Vec3f(glm::normalize(n)) : Vec3f(0.0f);
    // The mean distance of the samples that hit; +infinity where none did (the sky): an
    // empty pixel is behind everything, as depth compositing of OpenEXR's Z expects.
    image.depth[i] = p.depth_samples > 0 ? static_cast<float>(p.depth / p.depth_samples)
                                         : std::numeric_limits<float>::infinity();
  }
  return image;
}

}  // namespace

RenderResult render(const Scene& scene, const Lights& lights, const Camera& camera,
                    const RenderSettings& settings, const std::atomic<bool>* cancel,
                    const ProgressCallback& progress) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  PixelBuffer<PixelSums> pixels(size_t(settings.width) * settings.height);
  const bool adaptive_on = settings.noise_target > 0.0f;
  // Only an adaptive render keeps the halves (about 60 MB at 1280x720 with their scratch).
  AdaptiveState adaptive(adaptive_on ? pixels.size() : 0);
  StoppingRule rule;  // its window and floor as adaptive.h has them
  rule.target = settings.noise_target;
  rule.min_samples = settings.min_spp;
  rule.cap = settings.spp;
  const std::vector<uint32_t> order = tile_order(settings.width, settings.height);
  std::vector<uint32_t> active;  // the pass's pixels: those still sampling, in tile order
  const PassRenderer pass_renderer(scene, lights, camera, settings, pixels, adaptive);
  RenderResult result;
  std::mutex merge;
  std::atomic<size_t> units_done{0};
  const int threads =
      settings.threads > 0 ? settings.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  tbb::enumerable_thread_specific<PassWorkspace> workspaces;

  int done = 0;
  while (done < settings.spp) {
    int pass = next_pass_size(done, settings.spp);
    if (settings.time_budget > 0.0 && done > 0) {
      // Fit the next pass in what is left of the budget, at the rate measured so far.
      const double per_sample = elapsed() / done;
      const double left = settings.time_budget - elapsed();
      if (left < per_sample) break;
      pass = std::min(pass, std::max(1, static_cast<int>(left / per_sample)));
    }
    active.clear();
    for (const uint32_t pixel : order) {
      if (!adaptive_on || !adaptive.converged[pixel]) active.push_back(pixel);
    }
    const std::vector<WorkUnit> units = make_units(active.size(), pass);
    std::atomic<bool> cancelled{false};
    units_done = 0;
    arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<size_t>(0, units.size(), 1),
          [&](const tbb::blocked_range<size_t>& range) {
            for (size_t u = range.begin(); u != range.end(); ++u) {
              if (cancel && cancel->load(std::memory_order_relaxed)) {
                cancelled = true;
                return;
              }
              RayStats stats;
              RayLog hits, shadows;
              if (settings.record_rays) {
                stats.intersect_log = &hits;
                stats.occluded_log = &shadows;
              }
              const std::span<const uint32_t> unit_pixels =
                  std::span(active).subspan(units[u].begin, units[u].end - units[u].begin);
              pass_renderer.render(unit_pixels, done, done + pass, stats, workspaces.local());
              const std::lock_guard<std::mutex> lock(merge);
              result.rays.camera += stats.camera;
              result.rays.bounce += stats.bounce;
              result.rays.shadow += stats.shadow;
              result.intersect_rays.append(hits);
              result.occluded_rays.append(shadows);
              const double in_pass =
                  static_cast<double>(++units_done) / static_cast<double>(units.size());
              if (progress) {
                progress(settings.time_budget > 0.0
                             ? std::min(1.0, elapsed() / settings.time_budget)
                             : (done + pass * in_pass) / settings.spp);
              }
            }
          },
          tbb::simple_partitioner());
    });
    if (cancelled) {
      result.partial = true;
      break;
    }
    done += pass;
    // The rule is evaluated only where it can stop a pixel that has passes left: not
    // before min_spp, not after the last pass. It is serial (1.4 ms at 320×180), and the
    // other threads wait through it; at a 16 cap it ran 5 times where once will do.
    if (adaptive_on && done >= settings.min_spp && done < settings.spp &&
        update_converged(adaptive.halves, settings.width, settings.height, rule, adaptive.errors,
                         adaptive.window, adaptive.converged) == pixels.size()) {
      break;  // every pixel has stopped
    }
  }
  result.spp = done;
  result.image = resolve(pixels, settings.width, settings.height);
  for (const PixelSums& p : pixels) result.camera_samples += static_cast<uint64_t>(p.samples);
  result.seconds = elapsed();
  return result;
}

}  // namespace walk::rt

namespace walk::rt {

Lights make_lights(const SceneDesc& desc) {
  return Lights(Sky(desc.sky, desc.ground.enabled), desc.sun, desc.rect_lights);
}

RenderResult render_scene(const EmbreeDevice& device, const SceneDesc& desc,
                          const RenderSettings& settings, const std::atomic<bool>* cancel,
                          const ProgressCallback& progress) {
  const Scene scene(device, desc);
  const Lights lights = make_lights(desc);
  const Camera camera(desc.camera, settings.width, settings.height);
  return render(scene, lights, camera, settings, cancel, progress);
}

}  // namespace walk::rt
