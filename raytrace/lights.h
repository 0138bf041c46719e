// The lights next-event estimation samples: the sun (a disc of finite angular radius, so
// shadows are soft), the sky (sky.h), and one-sided rectangular area lights. Lights also
// answer the other half of MIS: the density NEE would have had for a direction a BSDF
// sample found by itself.
#pragma once

#include <optional>
#include <vector>

#include "raytrace/math.h"
#include "raytrace/sky.h"

namespace walk::rt {

struct SunLight {
  Vec3f direction{0.0f, 1.0f, 0.0f};  // towards the sun, unit
  float angular_radius = 0.0047f;     // rad (the real sun: 0.27°)
  Color irradiance{3.0f};             // on a surface facing the sun, W/m² per channel

  float cos_max() const { return std::cos(angular_radius); }
  // Uniform disc: E = L π sin²r.
  Color radiance() const;
};

// A direction within `cos_max` of +z, uniform in solid angle (pdf = 1 / (2π (1 − cos_max))),
// through Shirley and Chiu's concentric disc: the unit disc's point d goes to the direction
// at azimuth arg d with 1 − cos θ = |d|² (1 − cos_max), which keeps area to solid angle.
// For the sun's small disc the map is nearly the concentric disc itself, whose cells stay
// about square where the polar map's (r = √u, φ = 2πv) are wedges and rings. On the default
// still it left 7 % less of the direct sun's variance than the polar map (docs/render.md),
// though on a straight shadow edge alone the polar map does better: measured, not derived.
Vec3f sample_cone_concentric(const Vec2f& u, float cos_max);

struct RectLight {
  Vec3f corner, edge_u, edge_v;  // emits towards cross(edge_u, edge_v)
  Color radiance{1.0f};

  Vec3f normal() const { return glm::normalize(glm::cross(edge_u, edge_v)); }
  float area() const { return glm::length(glm::cross(edge_u, edge_v)); }
};

// The sky density NEE uses at a vertex of shading normal `normal`: RadianceUp where the
// normal is +y to within ~0.08° (the ground), where the directions it never draws (below the
// horizon) carry a cosine of at most ~1.4e-3 and are hidden by the ground itself anyway.
inline SkyDensity sky_density_at(const Vec3f& normal) {
  return normal.y >= 1.0f - 1e-6f ? SkyDensity::RadianceUp : SkyDensity::Radiance;
}

struct LightSample {
  Vec3f wi;        // from the shading point towards the light
  float distance;  // to the light (infinite lights: +inf)
  Color radiance;  // arriving along −wi
  float pdf;       // solid-angle density
};

// How a path gathers light: both strategies with MIS weights, or one alone (the tests
// check all three agree).
enum class LightStrategy { Mis, NeeOnly, BsdfOnly };

class Lights {
 public:
  Lights(Sky sky, std::optional<SunLight> sun, std::vector<RectLight> rects);

  // NEE samples every light once per bounce (there are at most a handful): choosing one
  // at random would trade the sun against the sky on each sample and leave grain on the
  // ground for no gain in speed.
  int count() const { return 2 + static_cast<int>(rects_.size()); }
  bool active(int light) const { return active_[light]; }
  // `sky_density`: the sky's sampling density at this vertex (sky_density_at). False: no
  // sample (`out` then holds nothing of use). Filled in place rather than returned as an
  // optional, which was built in pieces and read back whole: a store-forwarding stall on
  // every light sample (a tenth of next-event estimation's time).
  bool sample(int light, const Vec3f& p, const Vec2f& u, LightSample& out,
              SkyDensity sky_density = SkyDensity::Radiance) const;

  // Radiance of every infinite light along an escaping direction, each weighted against
  // NEE by the power heuristic (`bsdf_pdf` ≤ 0 means: the ray was not BSDF sampled, or
  // NEE is off, so weight 1). `sky_density`: the one NEE used at the vertex the ray left.
  Color escaped(const Vec3f& direction, float bsdf_pdf,
                SkyDensity sky_density = SkyDensity::Radiance) const;
  // Radiance of rect `index` seen from `origin` at `point`, MIS-weighted the same way.
  Color rect_hit(int index, const Vec3f& origin, const Vec3f& point, const Vec3f& direction,
                 float bsdf_pdf) const;

  // The light `sample` takes for the sun (inactive without one).
  int sun_index() const { return 0; }

  const Sky& sky() const { return sky_; }
  const std::optional<SunLight>& sun() const { return sun_; }
  const std::vector<RectLight>& rects() const { return rects_; }

 private:
  int sky_index() const { return 1; }
  int rect_index(int rect) const { return 2 + rect; }

  Sky sky_;
  std::optional<SunLight> sun_;
  std::vector<RectLight> rects_;
  std::vector<bool> active_;  // lights that emit anything: sun, sky, rects…
  // What every sample would otherwise recompute: the sun's frame, cone and radiance, and
  // each rect's unit normal and area.
  ShadingFrame sun_frame_{Vec3f(0.0f, 0.0f, 1.0f)};
  float sun_cos_max_ = 1.0f, sun_pdf_ = 0.0f;
  Color sun_radiance_{0.0f};
  struct RectGeometry {
    Vec3f normal;
    float area;
  };
  std::vector<RectGeometry> rect_geometry_;
};

}  // namespace walk::rt
