#include "integrator.h"

namespace walk::rt {

// A path between bounces: the ray it follows next, and what it still carries.
struct Integrator::Path {
  int sample;  // index into the batch's camera samples
  Ray ray;
  Color throughput{1.0f};
  float bsdf_pdf = 0.0f;  // density of the BSDF sample that made `ray`; 0 for the camera ray
};

// A path at a surface it scatters from.
struct Integrator::Vertex {
  int sample;
  Color throughput;  // as the path arrived
  SurfaceHit hit;
  Bsdf bsdf;
  ShadingFrame frame;
  Vec3f wo;  // towards where the path came from, in the shading frame
  float time;
};

// A light sample waiting for its shadow ray: what it adds if nothing is in the way.
struct Integrator::ShadowTest {
  int vertex;
  Color contribution;  // f · L · cos θ · w_MIS / pdf, before the path's throughput
};

void Integrator::trace(std::span<const Path> paths, bool camera, RayStats& stats,
                       std::vector<Ray>& rays, std::vector<std::optional<SurfaceHit>>& hits) const {
  rays.clear();
  for (const Path& p : paths) rays.push_back(p.ray);
  hits.resize(rays.size());
  (camera ? stats.camera : stats.bounce) += rays.size();
  if (stats.intersect_log)
    stats.intersect_log->insert(stats.intersect_log->end(), rays.begin(), rays.end());
  scene_.intersect(rays, hits);
}

void Integrator::shade(std::span<const Path> paths, std::span<const std::optional<SurfaceHit>> hits,
                       int depth, std::span<Color> radiance, std::span<FirstHit> first,
                       std::vector<Vertex>& vertices) const {
  const bool use_nee = settings_.strategy != LightStrategy::BsdfOnly;
  // Light found by a BSDF sample counts where NEE could not have found it (camera rays),
  // or always with MIS; NEE-only leaves it to NEE.
  const bool count_emission = depth == 0 || settings_.strategy != LightStrategy::NeeOnly;
  vertices.clear();
  for (size_t i = 0; i < paths.size(); ++i) {
    const Path& path = paths[i];
    const Ray& ray = path.ray;
    Color& total = radiance[path.sample];
    const float mis_pdf = (use_nee && depth > 0) ? path.bsdf_pdf : 0.0f;
    if (!hits[i]) {
      if (count_emission) total += path.throughput * lights_.escaped(ray.direction, mis_pdf);
      continue;
    }
    const SurfaceHit& hit = *hits[i];
    if (hit.kind == SurfaceKind::Light) {
      if (count_emission) {
        total += path.throughput *
                 lights_.rect_hit(hit.index, ray.origin, hit.position, ray.direction, mis_pdf);
      }
      continue;  // light panels reflect nothing
    }
    const Bsdf bsdf = depth > 0 && settings_.regularize_alpha > 0.0f
                          ? scene_.bsdf(hit).regularized(settings_.regularize_alpha)
                          : scene_.bsdf(hit);
    if (!first.empty() && depth == 0) first[path.sample] = {bsdf.albedo(), hit.normal, hit.t};
    if (depth >= settings_.max_depth) continue;
    const ShadingFrame frame(hit.normal);
    vertices.push_back(
        {path.sample, path.throughput, hit, bsdf, frame, frame.to_local(-ray.direction), ray.time});
  }
}

void Integrator::sample_lights(std::span<const Vertex> vertices, std::span<Sampler> samplers,
                               std::vector<ShadowTest>& tests,
                               std::vector<Ray>& shadow_rays) const {
  tests.clear();
  shadow_rays.clear();
  // Light by light, so each light's shadow rays (the sun's nearly parallel) share packets.
  for (int light = 0; light < lights_.count(); ++light) {
    for (size_t v = 0; v < vertices.size(); ++v) {
      const Vertex& vx = vertices[v];
      const Vec2f u = samplers[vx.sample].next_2d();  // drawn for every light: dimensions align
      const std::optional<LightSample> ls = lights_.sample(light, vx.hit.position, u);
      if (!ls || is_black(ls->radiance)) continue;
      const Vec3f wi_local = vx.frame.to_local(ls->wi);
      float bsdf_pdf;
      const Color f = vx.bsdf.eval_pdf(vx.wo, wi_local, &bsdf_pdf);
      if (is_black(f)) continue;
      const float weight =
          settings_.strategy == LightStrategy::Mis ? power_heuristic(ls->pdf, bsdf_pdf) : 1.0f;
      tests.push_back({static_cast<int>(v), f * ls->radiance * (wi_local.z * weight / ls->pdf)});
      const Vec3f origin = Scene::offset_origin(vx.hit.position, vx.hit.normal, ls->wi);
      // Stop short of an area light so the light's own quad does not shadow it.
      const float t_max = std::isinf(ls->distance) ? ls->distance : ls->distance * (1.0f - 1e-3f);
      shadow_rays.push_back({origin, ls->wi, t_max, vx.time});
    }
  }
}

void Integrator::add_unoccluded(std::span<const Vertex> vertices, std::span<const ShadowTest> tests,
                                std::span<const Ray> shadow_rays, RayStats& stats,
                                std::span<Color> radiance) const {
  stats.shadow += shadow_rays.size();
  if (stats.occluded_log) {
    stats.occluded_log->insert(stats.occluded_log->end(), shadow_rays.begin(), shadow_rays.end());
  }
  std::vector<uint8_t> blocked(shadow_rays.size());
  scene_.occluded(shadow_rays, blocked);
  // Each vertex sums its lights in light order, then weighs the sum by its throughput.
  std::vector<Color> direct(vertices.size(), Color(0.0f));
  for (size_t i = 0; i < tests.size(); ++i) {
    if (!blocked[i]) direct[tests[i].vertex] += tests[i].contribution;
  }
  for (size_t v = 0; v < vertices.size(); ++v) {
    radiance[vertices[v].sample] += vertices[v].throughput * direct[v];
  }
}

void Integrator::scatter(std::span<const Vertex> vertices, int depth, std::span<Sampler> samplers,
                         std::vector<Path>& next) const {
  next.clear();
  for (const Vertex& vx : vertices) {
    Sampler& sampler = samplers[vx.sample];
    const float u_lobe = vx.bsdf.has_two_lobes() ? sampler.next_1d() : 0.5f;
    const std::optional<BsdfSample> bs = vx.bsdf.sample(vx.wo, u_lobe, sampler.next_2d());
    if (!bs) continue;
    Color throughput = vx.throughput * (bs->f * (bs->wi.z / bs->pdf));
    if (depth + 1 >= settings_.roulette_depth) {
      // Survive in proportion to what the path still carries; reweight survivors.
      const float survive = std::min(0.95f, max_component(throughput));
      if (sampler.next_1d() >= survive) continue;
      throughput /= survive;
    }
    const Vec3f wi = vx.frame.to_world(bs->wi);
    next.push_back({vx.sample,
                    {Scene::offset_origin(vx.hit.position, vx.hit.normal, wi), wi,
                     std::numeric_limits<float>::infinity(), vx.time},
                    throughput,
                    bs->pdf});
  }
}

void Integrator::radiance(std::span<const Ray> camera_rays, std::span<Sampler> samplers,
                          std::span<Color> radiance, std::span<FirstHit> first,
                          RayStats& stats) const {
  std::vector<Path> paths, next;
  paths.reserve(camera_rays.size());
  for (size_t i = 0; i < camera_rays.size(); ++i) {
    paths.push_back({static_cast<int>(i), camera_rays[i]});
    radiance[i] = Color(0.0f);
  }
  std::vector<Ray> rays, shadow_rays;
  std::vector<std::optional<SurfaceHit>> hits;
  std::vector<Vertex> vertices;
  std::vector<ShadowTest> tests;
  for (int depth = 0; !paths.empty(); ++depth) {
    trace(paths, depth == 0, stats, rays, hits);
    shade(paths, hits, depth, radiance, first, vertices);
    if (settings_.strategy != LightStrategy::BsdfOnly) {
      sample_lights(vertices, samplers, tests, shadow_rays);
    }
    scatter(vertices, depth, samplers, next);
    if (!shadow_rays.empty()) add_unoccluded(vertices, tests, shadow_rays, stats, radiance);
    std::swap(paths, next);
  }
  if (settings_.clamp > 0.0f) {
    for (Color& c : radiance) {
      const float peak = max_component(c);
      if (peak > settings_.clamp) c *= settings_.clamp / peak;
    }
  }
}

Color Integrator::radiance(const Ray& camera_ray, Sampler& sampler, FirstHit* first,
                           RayStats& stats) const {
  Color c;
  radiance(std::span(&camera_ray, 1), std::span(&sampler, 1), std::span(&c, 1),
           first ? std::span(first, 1) : std::span<FirstHit>(), stats);
  return c;
}

}  // namespace walk::rt
