// GGX with Smith masking: the normals' projected area is the surface's (∫ D cos θh = 1),
// the visible normals' density is a density (Heitz's weak white furnace: ∫ G1 (wo·h)⁺ D /
// cos θo = 1), sampling visible normals draws it (χ²), and Schlick's Fresnel meets its ends.
#include <catch2/catch.hpp>
#include <random>

#include "chi_square.h"
#include "raytrace/microfacet.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {
Vec3f view(float degrees) {
  const float t = glm::radians(degrees);
  return glm::normalize(Vec3f(std::sin(t) * 0.6f, -std::sin(t) * 0.8f, std::cos(t)));
}
}  // namespace

TEST_CASE("ggx: the projected microfacet area is the macro-surface's") {
  for (const float alpha : {0.1f, 0.3f, 0.7f, 1.0f}) {
    const GgxDistribution ggx(alpha);
    INFO("alpha " << alpha);
    // Small α concentrates D near the pole; the fine grid there resolves it.
    const double area = integrate_sphere(
        [&](const Vec3f& h) { return double(ggx.d(h)) * std::max(0.0f, h.z); }, 400, 50);
    CHECK(area == Approx(1.0).epsilon(2e-3));
  }
}

TEST_CASE("ggx: weak white furnace: the visible normals' density integrates to 1") {
  for (const float alpha : {0.1f, 0.3f, 0.7f}) {
    for (const float degrees : {0.0f, 30.0f, 60.0f, 85.0f}) {
      const GgxDistribution ggx(alpha);
      const Vec3f wo = view(degrees);
      INFO("alpha " << alpha << ", theta_o " << degrees);
      const double total = integrate_sphere(
          [&](const Vec3f& h) { return double(ggx.visible_pdf(wo, h)); }, 400, 100);
      CHECK(total == Approx(1.0).epsilon(3e-3));
    }
  }
}

TEST_CASE("ggx: sampled visible normals follow visible_pdf (chi-square)") {
  const SphereBins bins;
  constexpr int kSamples = 400000;
  uint32_t seed = 21;
  for (const float alpha : {0.2f, 0.5f, 0.9f}) {
    for (const float degrees : {10.0f, 50.0f, 80.0f}) {
      const GgxDistribution ggx(alpha);
      const Vec3f wo = view(degrees);
      INFO("alpha " << alpha << ", theta_o " << degrees);
      std::mt19937 rng(seed++);
      std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
      std::vector<double> counts(bins.size(), 0.0);
      int unit = 0;  // samples that are unit vectors
      for (int k = 0; k < kSamples; ++k) {
        const Vec3f h = ggx.sample_visible(wo, {uniform(rng), uniform(rng)});
        unit += std::abs(glm::length(h) - 1.0f) < 1e-4f;
        counts[bins.bin_of(h)] += 1.0;
      }
      CHECK(unit == kSamples);
      const auto expected =
          bins.expected([&](const Vec3f& h) { return double(ggx.visible_pdf(wo, h)); }, kSamples);
      CHECK(chi_square_p_value(counts, expected) > 1e-4);
    }
  }
}

TEST_CASE("ggx: masking is 1 at normal incidence and falls towards grazing") {
  const GgxDistribution ggx(0.5f);
  CHECK(ggx.g1(Vec3f(0, 0, 1)) == Approx(1.0f));
  float previous = 1.0f;
  for (const float degrees : {20.0f, 45.0f, 70.0f, 89.0f}) {
    const float g1 = ggx.g1(view(degrees));
    CHECK(g1 < previous);
    CHECK(g1 > 0.0f);
    previous = g1;
  }
  // Height-correlated G2 is at most either G1 and at least their product.
  const Vec3f wo = view(30.0f), wi = view(70.0f);
  CHECK(ggx.g(wo, wi) <= std::min(ggx.g1(wo), ggx.g1(wi)));
  CHECK(ggx.g(wo, wi) >= ggx.g1(wo) * ggx.g1(wi));
}

TEST_CASE("schlick: F0 at normal incidence, 1 at grazing, monotone between") {
  const Color f0(0.04f, 0.5f, 0.9f);
  CHECK(fresnel_schlick(f0, 1.0f).r == Approx(0.04f));
  CHECK(fresnel_schlick(f0, 0.0f).g == Approx(1.0f));
  CHECK(fresnel_schlick(f0, 0.5f).r > 0.04f);
  CHECK(fresnel_schlick(f0, 0.5f).r < fresnel_schlick(f0, 0.2f).r);
}
