#include "raytrace/filter.h"

#include <vector>

namespace walk::rt {

GaussianFilter::GaussianFilter(float radius, float sigma) : radius_(radius) {
  // The truncated Gaussian's CDF on a fine grid (trapezoids), then inverted.
  constexpr int kSteps = 4096;
  const float edge = std::exp(-radius * radius / (2.0f * sigma * sigma));
  auto weight = [&](float x) {
    return std::max(0.0f, std::exp(-x * x / (2.0f * sigma * sigma)) - edge);
  };
  std::vector<double> cdf(kSteps + 1, 0.0);
  const double dx = 2.0 * radius / kSteps;
  for (int i = 0; i < kSteps; ++i) {
    const auto x0 = static_cast<float>(-radius + i * dx), x1 = static_cast<float>(x0 + dx);
    cdf[i + 1] = cdf[i] + 0.5 * (weight(x0) + weight(x1)) * dx;
  }
  int i = 0;
  for (int k = 0; k <= kEntries; ++k) {
    const double target = cdf[kSteps] * k / kEntries;
    while (i < kSteps - 1 && cdf[i + 1] < target) ++i;
    const double width = cdf[i + 1] - cdf[i];
    const double t = width > 0.0 ? std::clamp((target - cdf[i]) / width, 0.0, 1.0) : 0.0;
    inverse_cdf_[k] = static_cast<float>(-radius + (i + t) * dx);
  }
}

float GaussianFilter::offset(float u) const {
  const float f = u * kEntries;
  const int k = std::min(static_cast<int>(f), kEntries - 1);
  return glm::mix(inverse_cdf_[k], inverse_cdf_[k + 1], f - static_cast<float>(k));
}

Vec2f GaussianFilter::sample(const Vec2f& u) const {
  return {offset(u.x), offset(u.y)};
}

}  // namespace walk::rt
