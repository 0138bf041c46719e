// The sky: a uniform radiance, a horizon-to-zenith gradient, or a clear-sky daylight
// model (Preetham, Shirley & Smits 1999: Perez luminance and chromaticity distributions
// driven by turbidity and the sun's elevation). The sun's disc is a separate light
// (lights.h); this is only the scattered skylight. y is up.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "raytrace/distribution.h"
#include "raytrace/math.h"

namespace walk::rt {

enum class SkyKind { Uniform, Gradient, Daylight };
// The names, in the shape of solver/base/enum_names.h's tables (which this engine cannot
// include), so the programs parse them with its parse_enum.
struct SkyName {
  SkyKind value;
  const char* name;
};
inline constexpr std::array<SkyName, 3> kSkyNames{{
    {SkyKind::Uniform, "uniform"},
    {SkyKind::Gradient, "gradient"},
    {SkyKind::Daylight, "daylight"},
}};
const char* sky_name(SkyKind kind);  // "uniform", "gradient", "daylight"

struct SkySettings {
  SkyKind kind = SkyKind::Daylight;
  Color uniform{1.0f};                    // uniform: radiance in every direction
  Color zenith{0.25f, 0.45f, 0.95f};      // gradient: straight up
  Color horizon{0.85f, 0.9f, 1.0f};       // gradient: at the horizon
  Color below{0.2f, 0.19f, 0.18f};        // gradient: below the horizon
  float turbidity = 3.0f;                 // daylight: 2 (very clear) … 10 (hazy)
  Vec3f sun_direction{0.0f, 1.0f, 0.0f};  // daylight: towards the sun, unit
  float scale = 1.0f;                     // daylight: radiance per kcd/m² of the model
};

// Directions are parameterised by Lambert's equal-area map of each hemisphere onto the
// unit disc, p = (x, z) / √(1 + |y|): no trigonometry either way, and dω = 2 dA, so a
// grid over the disc has cells of (nearly) equal solid angle. The upper hemisphere's
// disc is the square [−1,1]² in rows 0…n−1 of the grids, the lower one's in rows n…2n−1.
struct SkyMap {
  static Vec2f to_disc(const Vec3f& d) { return Vec2f(d.x, d.z) / std::sqrt(1.0f + std::abs(d.y)); }
  static Vec3f from_disc(const Vec2f& p, bool lower);
};

// Which density the sky's samples follow. Radiance: ∝ radiance × solid angle, for any
// surface. RadianceUp: ∝ radiance × max(0, y), the irradiance integrand of a surface facing
// +y exactly (the ground): no sample is spent where its cosine is ≈ 0, and none below the
// horizon, where such a surface sees nothing.
enum class SkyDensity { Radiance, RadianceUp };

class Sky {
 public:
  // `ground_below`: an opaque ground hides the lower hemisphere from everything above it,
  // so sampling spends only a token share of samples there (not none: they stay
  // unbiased where the ground ends).
  explicit Sky(const SkySettings& settings, bool ground_below = false);

  Color radiance(const Vec3f& direction) const;
  // A direction drawn roughly in proportion to `density`, and its density.
  Vec3f sample(const Vec2f& u, float* pdf, SkyDensity density = SkyDensity::Radiance) const;
  // The same, with the radiance along it (read from the disc point the sample starts
  // from, rather than mapping the direction back to it).
  Vec3f sample(const Vec2f& u, float* pdf, Color* radiance,
               SkyDensity density = SkyDensity::Radiance) const;
  float pdf(const Vec3f& direction, SkyDensity density = SkyDensity::Radiance) const;
  // radiance(direction), and *pdf = pdf(direction), mapping the direction to its disc once.
  Color radiance_and_pdf(const Vec3f& direction, float* pdf,
                         SkyDensity density = SkyDensity::Radiance) const;
  // Mean luminance over the whole sphere: how bright the sky is, for light selection.
  float mean_luminance() const { return mean_luminance_; }
  const SkySettings& settings() const { return settings_; }

 private:
  Color daylight(const Vec3f& direction) const;
  Color evaluate(const Vec3f& direction) const;  // the model itself, uncached
  Color table_lookup(const Vec3f& direction) const;
  Color table_lookup(const Vec2f& disc_point, bool lower) const;
  float pdf(const Vec2f& disc_point, bool lower, SkyDensity density) const;
  const Distribution2D& distribution(SkyDensity density) const {
    return density == SkyDensity::RadianceUp ? *up_distribution_ : *distribution_;
  }

  SkySettings settings_;
  // Preetham's zenith values and Perez coefficients for Y, x, y (computed once).
  float zenith_Y_ = 0, zenith_x_ = 0, zenith_y_ = 0;
  float perez_[3][5] = {};
  float theta_sun_ = 0;
  std::unique_ptr<Distribution2D> distribution_, up_distribution_;
  // The daylight model is costly (exp, acos, a colour transform): it is tabulated once on
  // a fine grid over both discs and looked up bilinearly.
  std::vector<Color> table_;
  float mean_luminance_ = 0;
};

}  // namespace walk::rt
