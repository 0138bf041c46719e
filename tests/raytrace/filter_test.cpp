// The Gaussian reconstruction filter, sampled: offsets stay within the radius and reach
// it, are symmetric about the pixel centre, and are distributed as the truncated
// Gaussian (minus its value at the edge, so it reaches 0 there) that the filter is, to
// within what its table can draw.
#include <catch2/catch.hpp>

#include "raytrace/filter.h"

using namespace walk::rt;

namespace {
// ∫ (exp(−x²/2σ²) − exp(−r²/2σ²)) dx over [a, b] ⊂ [−r, r], in closed form.
double filter_integral(double a, double b, double radius, double sigma) {
  const double s = sigma * std::sqrt(2.0);
  const double edge = std::exp(-radius * radius / (2.0 * sigma * sigma));
  return sigma * std::sqrt(M_PI / 2.0) * (std::erf(b / s) - std::erf(a / s)) - edge * (b - a);
}
}  // namespace

TEST_CASE("filter: offsets lie in the support and reach its ends, symmetric") {
  const GaussianFilter filter(1.5f, 0.5f);
  CHECK(filter.radius() == 1.5f);
  CHECK(filter.offset(0.0f) == Approx(-1.5f).margin(1e-3));
  CHECK(filter.offset(1.0f) == Approx(1.5f).margin(1e-3));
  CHECK(filter.offset(0.5f) == Approx(0.0f).margin(1e-4));
  for (int k = 0; k <= 1000; ++k) {
    const float u = static_cast<float>(k) / 1000.0f;
    CHECK(std::abs(filter.offset(u)) <= 1.5f);
    CHECK(filter.offset(u) == Approx(-filter.offset(1.0f - u)).margin(2e-4));
    if (k > 0) CHECK(filter.offset(u) >= filter.offset(static_cast<float>(k - 1) / 1000.0f));
  }
}

TEST_CASE("filter: the drawn density is within 1% of the truncated Gaussian (total variation)") {
  // The inverse CDF is a 256-entry table interpolated linearly, so the density drawn is
  // piecewise constant between entries, a little heavier in the tails than the Gaussian:
  // total variation 0.27% for the renderer's filter, enough for a χ² test of 3e5 random
  // samples to tell them apart (p < 1e-10). Measured here without noise: u on a fine
  // lattice, each offset weighted 1/n.
  for (const auto& [radius, sigma] : {std::pair{1.5, 0.5}, std::pair{2.0, 0.8}}) {
    const GaussianFilter filter(static_cast<float>(radius), static_cast<float>(sigma));
    constexpr int kBins = 60, kLattice = 1 << 20;
    std::vector<double> drawn(kBins, 0.0);
    for (int k = 0; k < kLattice; ++k) {
      const float o = filter.offset(static_cast<float>((k + 0.5) / kLattice));
      drawn[std::clamp(int((o + radius) / (2.0 * radius) * kBins), 0, kBins - 1)] += 1.0 / kLattice;
    }
    const double total = filter_integral(-radius, radius, radius, sigma);
    const double width = 2.0 * radius / kBins;
    double variation = 0.0;
    for (int b = 0; b < kBins; ++b) {
      const double a = -radius + b * width;
      variation += 0.5 * std::abs(drawn[b] - filter_integral(a, a + width, radius, sigma) / total);
    }
    INFO("radius " << radius << ", sigma " << sigma << ": total variation " << variation);
    CHECK(variation < 0.01);
  }
}

TEST_CASE("filter: the 2-D offset's variance is the truncated Gaussian's, per axis") {
  const double radius = 1.5, sigma = 0.5;
  const GaussianFilter filter(static_cast<float>(radius), static_cast<float>(sigma));
  // E[x²] of the filter by quadrature of its closed form (independent of the tables).
  double moment = 0.0, mass = 0.0;
  const double edge = std::exp(-radius * radius / (2.0 * sigma * sigma));
  constexpr int kSteps = 20000;
  for (int i = 0; i < kSteps; ++i) {
    const double x = -radius + (i + 0.5) * 2.0 * radius / kSteps;
    const double w = std::exp(-x * x / (2.0 * sigma * sigma)) - edge;
    moment += x * x * w;
    mass += w;
  }
  constexpr int kSamples = 1 << 16;
  double sx = 0.0, sy = 0.0, sxy = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    // A stratified lattice (Fibonacci-like): exact enough to compare moments closely.
    const Vec2f o = filter.sample({static_cast<float>((k + 0.5) / kSamples),
                                   static_cast<float>(std::fmod(k * 0.6180339887, 1.0))});
    sx += double(o.x) * o.x;
    sy += double(o.y) * o.y;
    sxy += double(o.x) * o.y;
  }
  // The table's heavier tails (above) make the variance 0.6% larger than the Gaussian's.
  CHECK(sx / kSamples == Approx(moment / mass).epsilon(1e-2));
  CHECK(sy / kSamples == Approx(moment / mass).epsilon(1e-2));
  CHECK(std::abs(sxy / kSamples) < 5e-3);
}
