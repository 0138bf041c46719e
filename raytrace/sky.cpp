#include "sky.h"

#include <vector>

namespace walk::rt {

namespace {

constexpr int kGridWidth = 128;   // longitude cells of the sampling grid
constexpr int kGridHeight = 64;   // latitude cells
constexpr int kTableWidth = 256;  // radiance table, 1.4° a cell (fits in L2)
constexpr int kTableHeight = 128;

// Latitude–longitude parameterisation of the sphere, θ from +y.
Vec3f direction_at(const Vec2f& uv) {
  const float theta = uv.y * kPiF, phi = uv.x * 2.0f * kPiF;
  return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

Vec2f uv_of(const Vec3f& d) {
  float phi = std::atan2(d.z, d.x);
  if (phi < 0.0f) phi += 2.0f * kPiF;
  const float theta = std::acos(std::clamp(d.y, -1.0f, 1.0f));
  return {std::min(phi / (2.0f * kPiF), 0x1.fffffep-1f), std::min(theta / kPiF, 0x1.fffffep-1f)};
}

// Perez et al.'s sky distribution: (1 + A e^{B/cos θ})(1 + C e^{Dγ} + E cos²γ).
float perez(const float c[5], float cos_theta, float gamma, float cos_gamma) {
  return (1.0f + c[0] * std::exp(c[1] / std::max(cos_theta, 1e-2f))) *
         (1.0f + c[2] * std::exp(c[3] * gamma) + c[4] * cos_gamma * cos_gamma);
}

Color xyY_to_linear_srgb(float x, float y, float Y) {
  const float X = x * Y / y, Z = (1.0f - x - y) * Y / y;
  return {3.2406f * X - 1.5372f * Y - 0.4986f * Z, -0.9689f * X + 1.8758f * Y + 0.0415f * Z,
          0.0557f * X - 0.2040f * Y + 1.0570f * Z};
}

}  // namespace

const char* sky_name(SkyKind kind) {
  switch (kind) {
    case SkyKind::Uniform:
      return "uniform";
    case SkyKind::Gradient:
      return "gradient";
    case SkyKind::Daylight:
      return "daylight";
  }
  return "?";
}

Sky::Sky(const SkySettings& settings) : settings_(settings) {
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
    table_.resize(size_t(kTableWidth) * (kTableHeight + 1));
    for (int y = 0; y <= kTableHeight; ++y) {
      for (int x = 0; x < kTableWidth; ++x) {
        const Vec2f uv{static_cast<float>(x) / kTableWidth, static_cast<float>(y) / kTableHeight};
        table_[size_t(y) * kTableWidth + x] = evaluate(direction_at(uv));
      }
    }
  }
  // The sampling grid: radiance × sin θ, so equal-area cells weigh equally.
  std::vector<float> weights(kGridWidth * kGridHeight);
  double total = 0.0;
  for (int y = 0; y < kGridHeight; ++y) {
    for (int x = 0; x < kGridWidth; ++x) {
      const Vec2f uv{(static_cast<float>(x) + 0.5f) / kGridWidth,
                     (static_cast<float>(y) + 0.5f) / kGridHeight};
      const float sin_theta = std::sin(uv.y * kPiF);
      const float lum = std::max(luminance(radiance(direction_at(uv))), 0.0f);
      weights[y * kGridWidth + x] = lum * sin_theta;
      total += lum * sin_theta;
    }
  }
  // Σ lum sinθ ΔθΔφ / 4π with ΔθΔφ = 2π² / cells.
  mean_luminance_ =
      static_cast<float>(total * 2.0 * kPi * kPi / (kGridWidth * kGridHeight) / (4.0 * kPi));
  distribution_ = std::make_unique<Distribution2D>(weights, kGridWidth, kGridHeight);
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
  const Vec2f uv = uv_of(d);
  const float fx = uv.x * kTableWidth, fy = uv.y * kTableHeight;
  const int x0 = static_cast<int>(fx), y0 = std::min(static_cast<int>(fy), kTableHeight - 1);
  const float tx = fx - static_cast<float>(x0), ty = fy - static_cast<float>(y0);
  auto at = [&](int x, int y) { return table_[size_t(y) * kTableWidth + (x % kTableWidth)]; };
  return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), tx),
                  glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), tx), ty);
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

Vec3f Sky::sample(const Vec2f& u, float* pdf) const {
  float pdf_uv;
  const Vec2f uv = distribution_->sample(u, &pdf_uv);
  const float sin_theta = std::sin(uv.y * kPiF);
  *pdf = sin_theta > 0.0f ? pdf_uv / (2.0f * kPiF * kPiF * sin_theta) : 0.0f;
  return direction_at(uv);
}

float Sky::pdf(const Vec3f& d) const {
  const Vec2f uv = uv_of(d);
  const float sin_theta = std::sin(uv.y * kPiF);
  return sin_theta > 0.0f ? distribution_->pdf(uv) / (2.0f * kPiF * kPiF * sin_theta) : 0.0f;
}

}  // namespace walk::rt
