// Piecewise-constant distributions: samples land with the density they report (χ²), the
// density integrates to 1, empty cells are never drawn, and the mapping from u is monotone
// (so stratified numbers stay stratified).
#include <catch2/catch.hpp>
#include <random>

#include "chi_square.h"
#include "raytrace/distribution.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {
const std::vector<float> kWeights = {0.0f, 1.0f, 3.0f, 0.5f, 0.0f, 0.0f, 7.0f, 2.0f, 0.25f, 1.0f};
constexpr int kCells = 10;

// The middle of cell i of n, as a float in [0, 1).
float middle(int i, int n) {
  return (static_cast<float>(i) + 0.5f) / static_cast<float>(n);
}
}  // namespace

TEST_CASE("distribution1d: the integral is the weights' mean, the pdf integrates to 1") {
  const Distribution1D d(kWeights);
  double sum = 0.0;
  for (const float w : kWeights) sum += w;
  CHECK(d.integral() == Approx(sum / kCells));
  double integral = 0.0;
  constexpr int kSteps = 10000;
  for (int i = 0; i < kSteps; ++i) integral += d.pdf(middle(i, kSteps)) / kSteps;
  CHECK(integral == Approx(1.0).epsilon(1e-4));
  // The density in a cell is its weight over the integral.
  CHECK(d.pdf(0.65f) == Approx(7.0 / (sum / kCells)));
}

TEST_CASE("distribution1d: samples follow the pdf, never in an empty cell, monotone in u") {
  const Distribution1D d(kWeights);
  constexpr int kBins = 40, kSamples = 200000;  // four bins a cell
  std::vector<double> counts(kBins, 0.0), expected(kBins, 0.0);
  std::mt19937 rng(8);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  int wrong = 0;  // samples outside [0, 1), in an empty or another cell, or with another pdf
  for (int k = 0; k < kSamples; ++k) {
    float pdf = 0.0f;
    int cell = -1;
    const float x = d.sample(uniform(rng), &pdf, &cell);
    wrong += !(x >= 0.0f && x < 1.0f) || cell != static_cast<int>(x * kCells) ||
             !(kWeights[size_t(cell)] > 0.0f) || pdf != d.pdf(x);
    counts[std::min(static_cast<int>(x * kBins), kBins - 1)] += 1.0;
  }
  CHECK(wrong == 0);
  for (int b = 0; b < kBins; ++b) expected[b] = kSamples * d.pdf(middle(b, kBins)) / kBins;
  CHECK(chi_square_p_value(counts, expected) > 1e-4);
  float previous = -1.0f;
  for (int k = 0; k <= 1000; ++k) {
    const float x =
        d.sample(std::min(static_cast<float>(k) / 1000.0f, 0x1.fffffep-1f), nullptr, nullptr);
    CHECK(x >= previous);
    previous = x;
  }
}

TEST_CASE("distribution1d: all-zero weights sample uniformly") {
  const Distribution1D d(std::vector<float>(4, 0.0f));
  CHECK(d.integral() == 0.0f);
  float pdf = 0.0f;
  CHECK(d.sample(0.3f, &pdf, nullptr) == Approx(0.3f));
  CHECK(pdf == 1.0f);
}

TEST_CASE("distribution2d: samples follow the pdf, which integrates to 1") {
  constexpr int kW = 8, kH = 5;
  std::vector<float> weights(kW * kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x)
      weights[y * kW + x] = (x == 3) ? 0.0f : float((x + 1) * (y + 2) % 7);
  }
  const Distribution2D d(weights, kW, kH);
  double integral = 0.0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) integral += d.pdf({middle(x, kW), middle(y, kH)}) / (kW * kH);
  }
  CHECK(integral == Approx(1.0).epsilon(1e-5));
  // The density of a cell is its weight over the mean weight.
  double mean = 0.0;
  for (const float w : weights) mean += w / (kW * kH);
  CHECK(d.pdf({middle(5, kW), middle(2, kH)}) == Approx(weights[2 * kW + 5] / mean).epsilon(1e-5));

  constexpr int kSamples = 200000;
  std::vector<double> counts(kW * kH, 0.0), expected(kW * kH, 0.0);
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  int wrong = 0;  // samples in an empty cell or with another pdf
  for (int k = 0; k < kSamples; ++k) {
    float pdf = 0.0f;
    const Vec2f p = d.sample({uniform(rng), uniform(rng)}, &pdf);
    const int cell = std::min(int(p.y * kH), kH - 1) * kW + std::min(int(p.x * kW), kW - 1);
    wrong += !(weights[size_t(cell)] > 0.0f) || pdf != d.pdf(p);
    counts[size_t(cell)] += 1.0;
  }
  CHECK(wrong == 0);
  for (int i = 0; i < kW * kH; ++i) expected[i] = kSamples * weights[i] / (mean * kW * kH);
  CHECK(chi_square_p_value(counts, expected) > 1e-4);
}
