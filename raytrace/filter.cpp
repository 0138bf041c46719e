#include "filter.h"

#include <vector>

namespace walk::rt {

namespace {
std::vector<float> gaussian_table(float radius, float sigma) {
  constexpr int kCells = 64;
  std::vector<float> w(kCells);
  const float edge = std::exp(-radius * radius / (2.0f * sigma * sigma));
  for (int i = 0; i < kCells; ++i) {
    const float x = -radius + 2.0f * radius * (static_cast<float>(i) + 0.5f) / kCells;
    w[i] = std::max(0.0f, std::exp(-x * x / (2.0f * sigma * sigma)) - edge);
  }
  return w;
}
}  // namespace

GaussianFilter::GaussianFilter(float radius, float sigma)
    : radius_(radius), distribution_(gaussian_table(radius, sigma)) {}

Vec2f GaussianFilter::sample(const Vec2f& u) const {
  const float x = distribution_.sample(u.x, nullptr, nullptr);
  const float y = distribution_.sample(u.y, nullptr, nullptr);
  return {(2.0f * x - 1.0f) * radius_, (2.0f * y - 1.0f) * radius_};
}

}  // namespace walk::rt
