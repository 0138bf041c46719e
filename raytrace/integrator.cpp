#include "raytrace/integrator.h"

namespace walk::rt {

void Integrator::trace(bool camera, RayStats& stats, PathWorkspace& w) const {
  std::vector<Ray>& rays = w.rays;
  rays.clear();
  for (const PathState& p : w.paths) rays.push_back(p.ray);
  w.hits.resize(rays.size());
  (camera ? stats.camera : stats.bounce) += rays.size();
  if (stats.intersect_log) stats.intersect_log->add(rays);
  scene_.intersect(rays, w.hits);
}

void Integrator::shade(int depth, std::span<Color> radiance, std::span<FirstHit> first,
                       PathWorkspace& w) const {
  const std::vector<PathState>& paths = w.paths;
  const std::vector<std::optional<SurfaceHit>>& hits = w.hits;
  std::vector<PathVertex>& vertices = w.vertices;
  const bool use_nee = settings_.strategy != LightStrategy::BsdfOnly;
  // Light found by a BSDF sample counts where NEE could not have found it (camera rays),
  // or always with MIS; NEE-only leaves it to NEE.
  const bool count_emission = depth == 0 || settings_.strategy != LightStrategy::NeeOnly;
  vertices.clear();
  for (size_t i = 0; i < paths.size(); ++i) {
    const PathState& path = paths[i];
    const Ray& ray = path.ray;
    Color& total = radiance[path.sample];
    const float mis_pdf = (use_nee && depth > 0) ? path.bsdf_pdf : 0.0f;
    if (!hits[i]) {
      if (count_emission)
        total += path.throughput * lights_.escaped(ray.direction, mis_pdf, path.sky_density);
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
    vertices.emplace_back(path, hit, bsdf);
  }
}

void Integrator::sample_lights(int depth, std::span<Sampler> samplers, PathWorkspace& w) const {
  const std::vector<PathVertex>& vertices = w.vertices;
  std::vector<ShadowTest>& tests = w.tests;
  std::vector<Ray>& shadow_rays = w.shadow_rays;
  tests.clear();
  shadow_rays.clear();
  // Light by light, so each light's shadow rays (the sun's nearly parallel) share packets.
  for (int light = 0; light < lights_.count(); ++light) {
    // Drawn for every light, so dimensions stay aligned; made points all at once. The sun
    // seen from the first vertex is drawn with the camera's last 2-D draw (the film offset;
    // the lens point with a thin lens) as one 4-D point: whether a sample is lit depends on
    // both where it lands (a penumbra or a lit edge moves across the pixel) and where on
    // the disc it looks, and a 4-D net stratifies the pairs that two 2-D nets pair at
    // random. (Pairing the later vertices' sun with the BSDF direction that found them
    // measured no gain, so they keep plain draws.)
    const bool paired = depth == 0 && light == lights_.sun_index();
    w.draws.clear();
    for (const PathVertex& vx : vertices) {
      Sampler& sampler = samplers[vx.sample];
      w.draws.push_back(paired ? sampler.draw_2d_with_previous() : sampler.draw_2d());
    }
    w.points.resize(w.draws.size());
    if (paired && w.sequence == SampleSequence::Sobol) {
      for (size_t v = 0; v < w.draws.size(); ++v) {
        w.points[v] = scrambled_point_dimensions23(w.draws[v]);
      }
    } else {
      points_2d(w.draws, w.sequence, w.points);
    }
    for (size_t v = 0; v < vertices.size(); ++v) {
      const PathVertex& vx = vertices[v];
      LightSample ls;
      if (!lights_.sample(light, vx.hit.position, w.points[v], ls, vx.sky_density) ||
          is_black(ls.radiance)) {
        continue;
      }
      const Vec3f wi_local = vx.frame.to_local(ls.wi);
      float bsdf_pdf;
      const Color f = vx.bsdf.eval_pdf(vx.wo, wi_local, &bsdf_pdf);
      if (is_black(f)) continue;
      // The power heuristic's weight over the light's density, w/p = p / (p² + p_bsdf²):
      // one division where w and then /p would take two.
      const float weight_over_pdf = settings_.strategy == LightStrategy::Mis
                                        ? ls.pdf / (ls.pdf * ls.pdf + bsdf_pdf * bsdf_pdf)
                                        : 1.0f / ls.pdf;
      // Filled in place: a temporary copied in would stall on store forwarding.
      ShadowTest& test = tests.emplace_back();
      test.vertex = static_cast<int>(v);
      test.contribution = f * ls.radiance * (wi_local.z * weight_over_pdf);
      Ray& ray = shadow_rays.emplace_back();
      ray.origin = Scene::offset_origin(vx.hit.position, vx.hit.normal, ls.wi);
      ray.direction = ls.wi;
      // Stop short of an area light so the light's own quad does not shadow it.
      ray.t_max = std::isinf(ls.distance) ? ls.distance : ls.distance * (1.0f - 1e-3f);
      ray.time = vx.time;
    }
  }
}

void Integrator::add_unoccluded(RayStats& stats, std::span<Color> radiance,
                                PathWorkspace& w) const {
  const std::vector<PathVertex>& vertices = w.vertices;
  const std::vector<ShadowTest>& tests = w.tests;
  const std::vector<Ray>& shadow_rays = w.shadow_rays;
  stats.shadow += shadow_rays.size();
  if (stats.occluded_log) stats.occluded_log->add(shadow_rays);
  std::vector<uint8_t>& blocked = w.blocked;
  blocked.resize(shadow_rays.size());
  scene_.occluded(shadow_rays, blocked);
  // Each vertex sums its lights in light order, then weighs the sum by its throughput.
  std::vector<Color>& direct = w.direct;
  direct.assign(vertices.size(), Color(0.0f));
  for (size_t i = 0; i < tests.size(); ++i) {
    if (!blocked[i]) direct[tests[i].vertex] += tests[i].contribution;
  }
  for (size_t v = 0; v < vertices.size(); ++v) {
    radiance[vertices[v].sample] += vertices[v].throughput * direct[v];
  }
}

void Integrator::scatter(int depth, std::span<Sampler> samplers, PathWorkspace& w) const {
  // Each path's direction and lobe choice draws, in its order; the points all at once.
  w.lobes.clear();
  w.draws.clear();
  for (const PathVertex& vx : w.vertices) {
    Sampler& sampler = samplers[vx.sample];
    // The lobe is chosen after the direction's draw, from the same shuffled index (one 3-D
    // Sobol' point), so each lobe's directions still cover the square evenly.
    w.draws.push_back(sampler.draw_2d());
    w.lobes.push_back(vx.bsdf.has_two_lobes() ? sampler.next_1d_with_previous() : 0.5f);
  }
  w.points.resize(w.draws.size());
  points_2d(w.draws, w.sequence, w.points);
  std::vector<PathState>& next = w.next;
  next.clear();
  for (size_t v = 0; v < w.vertices.size(); ++v) {
    const PathVertex& vx = w.vertices[v];
    BsdfSample bs;
    if (!vx.bsdf.sample(vx.wo, w.lobes[v], w.points[v], bs)) continue;
    Color throughput = vx.throughput * (bs.f * (bs.wi.z / bs.pdf));
    if (depth + 1 >= settings_.roulette_depth) {
      // Survive in proportion to what the path still carries; reweight survivors.
      const float survive = std::min(0.95f, max_component(throughput));
      if (samplers[vx.sample].next_1d() >= survive) continue;
      throughput /= survive;
    }
    const Vec3f wi = vx.frame.to_world(bs.wi);
    PathState& path = next.emplace_back();
    path.sample = vx.sample;
    path.ray.origin = Scene::offset_origin(vx.hit.position, vx.hit.normal, wi);
    path.ray.direction = wi;
    path.ray.t_max = std::numeric_limits<float>::infinity();
    path.ray.time = vx.time;
    path.throughput = throughput;
    path.bsdf_pdf = bs.pdf;
    path.sky_density = vx.sky_density;
  }
}

void Integrator::radiance(std::span<const Ray> camera_rays, std::span<Sampler> samplers,
                          std::span<Color> radiance, std::span<FirstHit> first, RayStats& stats,
                          PathWorkspace& w) const {
  w.sequence = samplers.empty() ? SampleSequence::Sobol : samplers.front().sequence();
  w.paths.clear();
  for (size_t i = 0; i < camera_rays.size(); ++i) {
    // Filled in place: a PathState built on the stack and copied in is read back in wider
    // pieces than it was written, and stalls on store forwarding (3 % of a still's CPU).
    PathState& path = w.paths.emplace_back();
    path.sample = static_cast<int>(i);
    path.ray = camera_rays[i];
    radiance[i] = Color(0.0f);
  }
  for (int depth = 0; !w.paths.empty(); ++depth) {
    trace(depth == 0, stats, w);
    shade(depth, radiance, first, w);
    w.shadow_rays.clear();
    if (settings_.strategy != LightStrategy::BsdfOnly) sample_lights(depth, samplers, w);
    scatter(depth, samplers, w);
    if (!w.shadow_rays.empty()) add_unoccluded(stats, radiance, w);
    std::swap(w.paths, w.next);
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
  PathWorkspace workspace;
  radiance(std::span(&camera_ray, 1), std::span(&sampler, 1), std::span(&c, 1),
           first ? std::span(first, 1) : std::span<FirstHit>(), stats, workspace);
  return c;
}

}  // namespace walk::rt
