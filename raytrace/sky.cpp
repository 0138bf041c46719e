#include "raytrace/sky.h"

#include <cstring>
#include <vector>

namespace walk::rt {

namespace {

constexpr int kGrid = 32;       // sampling cells across each hemisphere's disc
constexpr int kTable = 64;      // radiance table cells across each disc (~2.6° a cell)
constexpr int kSubsamples = 8;  // per cell side, for the part of a cell inside the disc
constexpr float kLowerShare = 1.0f / 64.0f;  // sampling weight below an opaque ground

// The centre of a grid cell (or a table node) of an n-wide grid over [−1,1]².
float grid_coordinate(float i, int n) {
  return 2.0f * i / static_cast<float>(n) - 1.0f;
}

// The point of the unit disc nearest p: table nodes outside it take the rim's value.
Vec2f clamp_to_disc(const Vec2f& p) {
  const float r2 = glm::dot(p, p);
  return r2 > 1.0f ? p / std::sqrt(r2) : p;
}

// Perez et al.'s sky distribution: (1 + A e^{B/cos θ})(1 + C e^{Dγ} + E cos²γ).
float perez(const float c[5], float cos_theta, float gamma, float cos_gamma) {
  return (1.0f + c[0] * std::exp(c[1] / std::max(cos_theta, 1e-2f))) *
         (1.0f + c[2] * std::exp(c[3] * gamma) + c[4] * cos_gamma * cos_gamma);
}

// Four floats in one register (GCC's and Clang's vector extension: SSE on x86-64, NEON
// on ARM), for the table's bilinear lookup.
using Float4 = float __attribute__((vector_size(16)));

// A colour and the next float after it (the table is padded so that one always exists).
Float4 load_color(const Color* c) {
  Float4 v;
  std::memcpy(&v, c, sizeof v);
  return v;
}

Float4 mix(Float4 a, Float4 b, float t) {
  return a * (1.0f - t) + b * t;
}

Color xyY_to_linear_srgb(float x, float y, float Y) {
  const float X = x * Y / y, Z = (1.0f - x - y) * Y / y;
  return {3.2406f * X - 1.5372f * Y - 0.4986f * Z, -0.9689f * X + 1.8758f * Y + 0.0415f * Z,
          0.0557f * X - 0.2040f * Y + 1.0570f * Z};
}

}  // namespace

Vec3f SkyMap::from_disc(const Vec2f& p, bool lower) {
  const float r2 = std::min(glm::dot(p, p), 1.0f);
  const float s = std::sqrt(2.0f - r2);  // √(1 + |y|) with |y| = 1 − r²
  return {p.x * s, lower ? r2 - 1.0f : 1.0f - r2, p.y * s};
}

const char* sky_name(SkyKind kind) {
  for (const SkyName& entry : kSkyNames) {
    if (entry.value == kind) return entry.name;
  }
  return "?";
}

Sky::Sky(const SkySettings& settings, bool ground_below) : settings_(settings) {
  const float T = settings_.turbidity;
  theta_sun_ = std::acos(std::clamp(settings_.sun_direction.y, 0.0f, 1.0f));
  const float ts = theta_sun_, ts2 = ts * ts, ts3 = ts2 * ts;
  const float chi = (4.0f / 9.0f - T / 120.0f) * (kPiF - 2.0f * ts);
  zenith_Y_ = (4.0453f * T - 4.9710f) * std::tan(chi) - 0.2155f * T + 2.4192f;
  zenith_x_ = T * T * (0.00166f * ts3 - 0.00375f * ts2 + 0.00209f * ts) +
              T * (-0.02903f * ts3 + 0.06377f * ts2 - 0.03202f * ts + 0.00394f) +
              (0.11693f * ts3 - 0.21196f * ts2 + 0.06052f * ts + 0.25886f);
  zenith_y_ = T * T * (0.00275f * ts3 - 0.00610f * ts2 + 0.00317f * ts) +
              T * (-0.04214f * ts3 + 0.08970f * ts2 - 0.04153f * ts + 0.00516f) +
              (0.15346f * ts3 - 0.26756f * ts2 + 0.06670f * ts + 0.26688f);
  const float coefficients[3][5] = {
      {0.1787f * T - 1.4630f, -0.3554f * T + 0.4275f, -0.0227f * T + 5.3251f, 0.1206f * T - 2.5771f,
       -0.0670f * T + 0.3703f},
      {-0.0193f * T - 0.2592f, -0.0665f * T + 0.0008f, -0.0004f * T + 0.2125f,
       -0.0641f * T - 0.8989f, -0.0033f * T + 0.0452f},
      {-0.0167f * T - 0.2608f, -0.0950f * T + 0.0092f, -0.0079f * T + 0.2102f,
       -0.0441f * T - 1.6537f, -0.0109f * T + 0.0529f}};
  std::copy(&coefficients[0][0], &coefficients[0][0] + 15, &perez_[0][0]);

  if (settings_.kind == SkyKind::Daylight) {
    // Nodes at the cell corners, (kTable + 1)² per disc, upper disc first.
    const int nodes = kTable + 1;
    // One entry more than the nodes: table_lookup reads each node as four floats, and the
    // last node's fourth is this padding.
    table_.resize(size_t(2) * nodes * nodes + 1, Color(0.0f));
    for (int half = 0; half < 2; ++half) {
      for (int j = 0; j < nodes; ++j) {
        for (int i = 0; i < nodes; ++i) {
          const Vec2f p = clamp_to_disc({grid_coordinate(static_cast<float>(i), kTable),
                                         grid_coordinate(static_cast<float>(j), kTable)});
          table_[(size_t(half) * nodes + j) * nodes + i] =
              evaluate(SkyMap::from_disc(p, half == 1));
        }
      }
    }
  }
  // The sampling grid: each cell weighs its mean luminance times the share of the cell
  // inside the disc (cells cut by the rim are sampled only where they are inside).
  // Every cell that touches the disc keeps some weight, so no direction has density 0.
  std::vector<float> weights(size_t(kGrid) * 2 * kGrid);
  // The same over the upper disc, each subsample weighed by its y as well (the lower
  // disc keeps weight 0: a surface facing +y sees none of it).
  std::vector<float> up_weights(weights.size(), 0.0f);
  double sphere_total = 0.0;  // ∫ luminance dω, for the mean
  const float cell = 2.0f / kGrid, sub = cell / kSubsamples;
  for (int half = 0; half < 2; ++half) {
    for (int j = 0; j < kGrid; ++j) {
      for (int i = 0; i < kGrid; ++i) {
        double sum = 0.0, up_sum = 0.0;
        int inside = 0;
        for (int b = 0; b < kSubsamples; ++b) {
          for (int a = 0; a < kSubsamples; ++a) {
            const Vec2f p{grid_coordinate(static_cast<float>(i), kGrid) +
                              (static_cast<float>(a) + 0.5f) * sub,
                          grid_coordinate(static_cast<float>(j), kGrid) +
                              (static_cast<float>(b) + 0.5f) * sub};
            if (glm::dot(p, p) > 1.0f) continue;
            ++inside;
            const Vec3f d = SkyMap::from_disc(p, half == 1);
            const float l = std::max(luminance(radiance(d)), 0.0f);
            sum += l;
            up_sum += l * std::max(d.y, 0.0f);
          }
        }
        // dω = 2 dA on the disc.
        sphere_total += sum * 2.0 * sub * sub;
        float w = static_cast<float>(sum / (kSubsamples * kSubsamples));
        float up_w = static_cast<float>(up_sum / (kSubsamples * kSubsamples));
        if (inside == 0) {
          // A sliver of the disc the subsamples missed: weigh it as one subsample at the
          // cell's point nearest the centre, if that point is inside.
          const Vec2f lo{grid_coordinate(static_cast<float>(i), kGrid),
                         grid_coordinate(static_cast<float>(j), kGrid)};
          const Vec2f nearest = glm::clamp(Vec2f(0.0f), lo, lo + Vec2f(cell));
          if (glm::dot(nearest, nearest) < 1.0f) {
            const Vec3f d = SkyMap::from_disc(nearest, half == 1);
            w = std::max(luminance(radiance(d)), 0.0f) / (kSubsamples * kSubsamples);
            up_w = w * std::max(d.y, 0.0f);
          }
        }
        if (half == 1 && ground_below) w *= kLowerShare;
        weights[(size_t(half) * kGrid + j) * kGrid + i] = w;
        if (half == 0) up_weights[size_t(j) * kGrid + i] = up_w;
      }
    }
  }
  mean_luminance_ = static_cast<float>(sphere_total / (4.0 * std::numbers::pi));
  distribution_ = std::make_unique<Distribution2D>(weights, kGrid, 2 * kGrid);
  up_distribution_ = std::make_unique<Distribution2D>(up_weights, kGrid, 2 * kGrid);
}

Color Sky::daylight(const Vec3f& d) const {
  const float cos_theta = std::max(d.y, 0.0f);
  const Vec3f& s = settings_.sun_direction;
  const float cos_gamma = std::clamp(glm::dot(d, s), -1.0f, 1.0f);
  const float gamma = std::acos(cos_gamma);
  const float cos_ts = std::cos(theta_sun_);
  float values[3];
  const float zenith[3] = {zenith_Y_, zenith_x_, zenith_y_};
  for (int i = 0; i < 3; ++i) {
    values[i] = zenith[i] * perez(perez_[i], cos_theta, gamma, cos_gamma) /
                perez(perez_[i], 1.0f, theta_sun_, cos_ts);
  }
  return glm::max(xyY_to_linear_srgb(values[1], values[2], values[0]) * settings_.scale, Color(0));
}

Color Sky::radiance(const Vec3f& d) const {
  return table_.empty() ? evaluate(d) : table_lookup(d);
}

Color Sky::table_lookup(const Vec3f& d) const {
  return table_lookup(SkyMap::to_disc(d), d.y < 0.0f);
}

Color Sky::table_lookup(const Vec2f& p, bool lower) const {
  const int nodes = kTable + 1;
  const float fx =
      std::clamp((p.x + 1.0f) * 0.5f * kTable, 0.0f, static_cast<float>(kTable) - 1e-3f);
  const float fy =
      std::clamp((p.y + 1.0f) * 0.5f * kTable, 0.0f, static_cast<float>(kTable) - 1e-3f);
  const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
  const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
  const Color* row = &table_[(size_t(lower) * nodes + y0) * nodes + x0];
  // glm::mix's a·(1 − t) + b·t, the three channels in one register: the same bits in a
  // third of the instructions (every sky sample and every escaping ray looks up here).
  const Float4 top = mix(load_color(&row[0]), load_color(&row[1]), tx);
  const Float4 bottom = mix(load_color(&row[nodes]), load_color(&row[nodes + 1]), tx);
  const Float4 c = mix(top, bottom, ty);
  return {c[0], c[1], c[2]};
}

Color Sky::evaluate(const Vec3f& d) const {
  switch (settings_.kind) {
    case SkyKind::Uniform:
      return settings_.uniform;
    case SkyKind::Gradient: {
      if (d.y < 0.0f) return settings_.below;
      const float t = std::pow(d.y, 0.5f);
      return glm::mix(settings_.horizon, settings_.zenith, t);
    }
    case SkyKind::Daylight: {
      // Below the horizon (seen only past the ground's edge, or by the table's
      // interpolation at the horizon) the sky continues its horizon colour: no seam.
      if (d.y < 0.0f) return daylight(glm::normalize(Vec3f(d.x, 0.0f, d.z) + Vec3f(0, 1e-6f, 0)));
      return daylight(d);
    }
  }
  return Color(0.0f);
}

// The grid's [0,1)² coordinates: x across the disc, y down the upper disc then the lower.
Vec3f Sky::sample(const Vec2f& u, float* pdf, SkyDensity density) const {
  Color ignored;
  return sample(u, pdf, &ignored, density);
}

Vec3f Sky::sample(const Vec2f& u, float* pdf, Color* radiance, SkyDensity density) const {
  float pdf_grid;
  const Vec2f g = distribution(density).sample(u, &pdf_grid);
  const bool lower = g.y >= 0.5f;
  const Vec2f p{2.0f * g.x - 1.0f, 4.0f * (lower ? g.y - 0.5f : g.y) - 1.0f};
  if (glm::dot(p, p) > 1.0f) {  // the part of a rim cell outside the disc: no sample
    *pdf = 0.0f;
    *radiance = Color(0.0f);
    return Vec3f(0.0f, 1.0f, 0.0f);
  }
  // The grid's unit square is 2 discs' squares of area 4 each: dA = 8 dg, and dω = 2 dA.
  *pdf = pdf_grid / 16.0f;
  const Vec3f d = SkyMap::from_disc(p, lower);
  *radiance = table_.empty() ? evaluate(d) : table_lookup(p, lower);
  return d;
}

float Sky::pdf(const Vec3f& d, SkyDensity density) const {
  return pdf(SkyMap::to_disc(d), d.y < 0.0f, density);
}

float Sky::pdf(const Vec2f& p, bool lower, SkyDensity density) const {
  const Vec2f g{(p.x + 1.0f) * 0.5f, ((p.y + 1.0f) * 0.5f + (lower ? 1.0f : 0.0f)) * 0.5f};
  return distribution(density).pdf(glm::min(g, Vec2f(0x1.fffffep-1f))) / 16.0f;
}

Color Sky::radiance_and_pdf(const Vec3f& d, float* pdf_out, SkyDensity density) const {
  const Vec2f p = SkyMap::to_disc(d);
  const bool lower = d.y < 0.0f;
  *pdf_out = pdf(p, lower, density);
  return table_.empty() ? evaluate(d) : table_lookup(p, lower);
}

}  // namespace walk::rt
