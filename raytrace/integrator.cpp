#include "integrator.h"

namespace walk::rt {

std::optional<SurfaceHit> Integrator::trace(const Ray& ray, RayStats& stats, bool camera) const {
  ++(camera ? stats.camera : stats.bounce);
  if (stats.intersect_log) stats.intersect_log->push_back(ray);
  return scene_.intersect(ray);
}

bool Integrator::visible(const Ray& ray, RayStats& stats) const {
  ++stats.shadow;
  if (stats.occluded_log) stats.occluded_log->push_back(ray);
  return !scene_.occluded(ray);
}

Color Integrator::sample_lights(const SurfaceHit& hit, const Bsdf& bsdf, const ShadingFrame& frame,
                                const Vec3f& wo, float time, Sampler& sampler,
                                RayStats& stats) const {
  Color total(0.0f);
  for (int light = 0; light < lights_.count(); ++light) {
    const Vec2f u = sampler.next_2d();  // drawn for every light, so dimensions stay aligned
    const std::optional<LightSample> ls = lights_.sample(light, hit.position, u);
    if (ls && !is_black(ls->radiance)) {
      total += light_contribution(*ls, hit, bsdf, frame, wo, time, stats);
    }
  }
  return total;
}

Color Integrator::light_contribution(const LightSample& ls, const SurfaceHit& hit, const Bsdf& bsdf,
                                     const ShadingFrame& frame, const Vec3f& wo, float time,
                                     RayStats& stats) const {
  const Vec3f wi_local = frame.to_local(ls.wi);
  float bsdf_pdf;
  const Color f = bsdf.eval_pdf(wo, wi_local, &bsdf_pdf);
  if (is_black(f)) return Color(0.0f);
  const Vec3f origin = Scene::offset_origin(hit.position, hit.normal, ls.wi);
  // Stop short of an area light so the light's own quad does not shadow it.
  const float t_max = std::isinf(ls.distance) ? ls.distance : ls.distance * (1.0f - 1e-3f);
  if (!visible({origin, ls.wi, t_max, time}, stats)) return Color(0.0f);
  const float weight =
      settings_.strategy == LightStrategy::Mis ? power_heuristic(ls.pdf, bsdf_pdf) : 1.0f;
  return f * ls.radiance * (wi_local.z * weight / ls.pdf);
}

Color Integrator::radiance(const Ray& camera_ray, Sampler& sampler, FirstHit* first,
                           RayStats& stats) const {
  const bool use_nee = settings_.strategy != LightStrategy::BsdfOnly;
  const bool use_bsdf_hits = settings_.strategy != LightStrategy::NeeOnly;
  Color radiance(0.0f), throughput(1.0f);
  Ray ray = camera_ray;
  float bsdf_pdf = 0.0f;  // density of the last BSDF sample; 0 for the camera ray
  for (int depth = 0;; ++depth) {
    const std::optional<SurfaceHit> hit = trace(ray, stats, depth == 0);
    // Light found by a BSDF sample counts where NEE could not have found it (camera
    // rays), or always with MIS; NEE-only leaves it to NEE.
    const bool count_emission = depth == 0 || use_bsdf_hits;
    const float mis_pdf = (use_nee && depth > 0) ? bsdf_pdf : 0.0f;
    if (!hit) {
      if (count_emission) radiance += throughput * lights_.escaped(ray.direction, mis_pdf);
      break;
    }
    if (hit->kind == SurfaceKind::Light) {
      if (count_emission) {
        radiance += throughput *
                    lights_.rect_hit(hit->index, ray.origin, hit->position, ray.direction, mis_pdf);
      }
      break;  // light panels reflect nothing
    }
    const Bsdf bsdf = depth > 0 && settings_.regularize_alpha > 0.0f
                          ? scene_.bsdf(*hit).regularized(settings_.regularize_alpha)
                          : scene_.bsdf(*hit);
    if (first && depth == 0) *first = {bsdf.albedo(), hit->normal, hit->t};
    if (depth >= settings_.max_depth) break;

    const ShadingFrame frame(hit->normal);
    const Vec3f wo = frame.to_local(-ray.direction);
    if (use_nee) {
      radiance += throughput * sample_lights(*hit, bsdf, frame, wo, ray.time, sampler, stats);
    }
    const float u_lobe = bsdf.has_two_lobes() ? sampler.next_1d() : 0.5f;
    const std::optional<BsdfSample> bs = bsdf.sample(wo, u_lobe, sampler.next_2d());
    if (!bs) break;
    throughput *= bs->f * (bs->wi.z / bs->pdf);
    bsdf_pdf = bs->pdf;
    const Vec3f wi = frame.to_world(bs->wi);
    ray = {Scene::offset_origin(hit->position, hit->normal, wi), wi,
           std::numeric_limits<float>::infinity(), ray.time};

    if (depth + 1 >= settings_.roulette_depth) {
      // Survive in proportion to what the path still carries; reweight survivors.
      const float survive = std::min(0.95f, max_component(throughput));
      if (sampler.next_1d() >= survive) break;
      throughput /= survive;
    }
  }
  if (settings_.clamp > 0.0f) {
    const float peak = max_component(radiance);
    if (peak > settings_.clamp) radiance *= settings_.clamp / peak;
  }
  return radiance;
}

}  // namespace walk::rt
