#include "raytrace/lights.h"

#include <limits>

namespace walk::rt {

namespace {
constexpr float kInfinity = std::numeric_limits<float>::infinity();

// The weight of a BSDF sample that found a light NEE could also have sampled.
float mis_weight(float light_pdf, float bsdf_pdf) {
  return bsdf_pdf > 0.0f ? power_heuristic(bsdf_pdf, light_pdf) : 1.0f;
}
}  // namespace

Vec3f sample_cone_concentric(const Vec2f& u, float cos_max) {
  const Vec2f d = sample_concentric_disk(u);
  const float r2 = d.x * d.x + d.y * d.y;
  if (!(r2 > 0.0f)) return {0.0f, 0.0f, 1.0f};
  const float cos_theta = 1.0f - r2 * (1.0f - cos_max);
  // sin θ / |d| = √((1 − cos θ)(1 + cos θ)) / |d| = √((1 − cos_max)(1 + cos θ)): no division.
  const float scale = std::sqrt((1.0f - cos_max) * (1.0f + cos_theta));
  return {d.x * scale, d.y * scale, cos_theta};
}

Color SunLight::radiance() const {
  const float s = std::sin(angular_radius);
  return irradiance / (kPiF * s * s);
}

Lights::Lights(Sky sky, std::optional<SunLight> sun, std::vector<RectLight> rects)
    : sky_(std::move(sky)), sun_(sun), rects_(std::move(rects)) {
  active_.push_back(sun_ && max_component(sun_->irradiance) > 0.0f);
  active_.push_back(sky_.mean_luminance() > 0.0f);
  for (const RectLight& r : rects_) active_.push_back(max_component(r.radiance) > 0.0f);
  if (sun_) {
    sun_frame_ = ShadingFrame(sun_->direction);
    sun_cos_max_ = sun_->cos_max();
    sun_pdf_ = 1.0f / (2.0f * kPiF * (1.0f - sun_cos_max_));
    sun_radiance_ = sun_->radiance();
  }
  for (const RectLight& r : rects_) rect_geometry_.push_back({r.normal(), r.area()});
}

bool Lights::sample(int light, const Vec3f& p, const Vec2f& u, LightSample& out,
                    SkyDensity sky_density) const {
  if (!active_[light]) return false;
  if (light == sun_index()) {
    out.wi = sun_frame_.to_world(sample_cone_concentric(u, sun_cos_max_));
    out.distance = kInfinity;
    out.radiance = sun_radiance_;
    out.pdf = sun_pdf_;
    return true;
  }
  if (light == sky_index()) {
    out.wi = sky_.sample(u, &out.pdf, &out.radiance, sky_density);
    out.distance = kInfinity;
    return out.pdf > 0.0f;
  }
  const RectLight& rect = rects_[light - 2];
  const RectGeometry& geometry = rect_geometry_[light - 2];
  const Vec3f q = rect.corner + u.x * rect.edge_u + u.y * rect.edge_v;
  const Vec3f to_light = q - p;
  const float dist2 = glm::dot(to_light, to_light);
  const float dist = std::sqrt(dist2);
  const Vec3f wi = to_light / dist;
  const float cos_light = -glm::dot(wi, geometry.normal);
  if (cos_light <= 0.0f || dist <= 0.0f) return false;
  out.wi = wi;
  out.distance = dist;
  out.radiance = rect.radiance;
  out.pdf = dist2 / (cos_light * geometry.area);
  return true;
}

Color Lights::escaped(const Vec3f& direction, float bsdf_pdf, SkyDensity sky_density) const {
  // The sky's density is only needed to weigh a BSDF sample (camera rays skip it).
  const bool weigh = bsdf_pdf > 0.0f && active_[sky_index()];
  float sky_pdf = 0.0f;
  const Color sky =
      weigh ? sky_.radiance_and_pdf(direction, &sky_pdf, sky_density) : sky_.radiance(direction);
  Color total = sky * mis_weight(sky_pdf, bsdf_pdf);
  if (sun_ && glm::dot(direction, sun_->direction) >= sun_cos_max_) {
    total += sun_radiance_ * mis_weight(sun_pdf_, bsdf_pdf);
  }
  return total;
}

Color Lights::rect_hit(int index, const Vec3f& origin, const Vec3f& point, const Vec3f& direction,
                       float bsdf_pdf) const {
  const RectLight& rect = rects_[index];
  const RectGeometry& geometry = rect_geometry_[index];
  const float cos_light = -glm::dot(direction, geometry.normal);
  if (cos_light <= 0.0f) return Color(0.0f);  // the back of the panel is black
  const Vec3f d = point - origin;
  const float pdf = glm::dot(d, d) / (cos_light * geometry.area);
  return rect.radiance * mis_weight(pdf, bsdf_pdf);
}

}  // namespace walk::rt
