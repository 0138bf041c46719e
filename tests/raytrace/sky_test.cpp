// The sky's importance sampling, checked against integrals computed independently (a
// fine latitude–longitude quadrature of the model): the map onto the discs is
// equal-area and inverts exactly, the sampling density is the one sample() draws from
// (it integrates to 1 less the rim cells' share outside the discs), and the sky-sampled estimate of
// ∫ L dω matches the quadrature — also when an opaque ground makes the lower hemisphere a token
// share. The upward density (∝ radiance × max(0, y), for the ground) integrates to 1 over the
// upper hemisphere, estimates a level surface's irradiance, and under a uniform sky leaves
// that estimate a small fraction of the closed-form variance of sampling ∝ solid angle.
#include <catch2/catch.hpp>
#include <cmath>

#include "raytrace/lights.h"
#include "raytrace/sampler.h"
#include "raytrace/sky.h"

using namespace walk::rt;

namespace {

SkySettings test_daylight() {
  SkySettings s;
  s.kind = SkyKind::Daylight;
  s.sun_direction = glm::normalize(Vec3f(0.6f, 0.45f, -0.3f));
  s.turbidity = 3.0f;
  return s;
}

// ∫ f(ω) dω over the sphere by the midpoint rule in (θ, φ).
template <class F>
double quadrature(F f, int n_theta = 720, int n_phi = 1440) {
  double sum = 0.0;
  const double dt = M_PI / n_theta, dp = 2.0 * M_PI / n_phi;
  for (int i = 0; i < n_theta; ++i) {
    const double theta = (i + 0.5) * dt;
    for (int j = 0; j < n_phi; ++j) {
      const double phi = (j + 0.5) * dp;
      const Vec3f d(static_cast<float>(std::sin(theta) * std::cos(phi)),
                    static_cast<float>(std::cos(theta)),
                    static_cast<float>(std::sin(theta) * std::sin(phi)));
      sum += f(d) * std::sin(theta) * dt * dp;
    }
  }
  return sum;
}

}  // namespace

TEST_CASE("the sky's disc map inverts exactly and is equal-area") {
  uint64_t state = 3;
  auto uniform = [&state] { return static_cast<float>(mix64(++state) >> 40) * 0x1p-24f; };
  for (int i = 0; i < 10000; ++i) {
    const float z = 2.0f * uniform() - 1.0f, phi = 2.0f * kPiF * uniform();
    const float r = std::sqrt(std::max(0.0f, 1.0f - z * z));
    const Vec3f d(r * std::cos(phi), z, r * std::sin(phi));
    const Vec2f p = SkyMap::to_disc(d);
    REQUIRE(glm::dot(p, p) <= 1.0f + 1e-5f);
    const Vec3f back = SkyMap::from_disc(p, d.y < 0.0f);
    REQUIRE(glm::length(back - d) < 2e-5f);
  }
  // Equal area: a disc of radius ρ holds the cap 1 − cos θ = ρ² of its hemisphere, so
  // the solid angle within radius ρ is 2πρ² (the whole disc: 2π, the hemisphere).
  for (float rho : {0.25f, 0.5f, 0.9f}) {
    const Vec3f rim = SkyMap::from_disc({rho, 0.0f}, false);
    CHECK(1.0f - rim.y == Approx(rho * rho).margin(1e-6));
  }
}

TEST_CASE("the sky's density integrates to 1 less the share of samples it rejects") {
  // Cells cut by a disc's rim put part of their mass outside it; sample() returns no
  // direction there. What the density misses over the sphere is exactly that share.
  for (bool ground : {false, true}) {
    const Sky sky(test_daylight(), ground);
    const double total = quadrature([&](const Vec3f& d) { return sky.pdf(d); });
    const int n = 1 << 16;
    int rejected = 0;
    for (int i = 0; i < n; ++i) {
      Sampler sampler(8, 0, static_cast<uint32_t>(i));
      float pdf = 0.0f;
      sky.sample(sampler.next_2d(), &pdf);
      if (!(pdf > 0.0f)) ++rejected;
    }
    const double share = static_cast<double>(rejected) / n;
    INFO("ground " << ground << ": density integral " << total << ", rejected " << share);
    CHECK(share < 0.05);
    CHECK(total == Approx(1.0 - share).margin(0.003));
  }
}

TEST_CASE("sample() draws from the density pdf() reports, and estimates the integral of L") {
  const Sky plain(test_daylight());
  const double reference = quadrature([&](const Vec3f& d) { return luminance(plain.radiance(d)); });
  for (bool ground : {false, true}) {
    const Sky sky(test_daylight(), ground);
    double estimate = 0.0, lower_share = 0.0;
    const int n = 1 << 16;
    for (int i = 0; i < n; ++i) {
      Sampler sampler(5, 0, static_cast<uint32_t>(i));
      float pdf = 0.0f;
      const Vec3f d = sky.sample(sampler.next_2d(), &pdf);
      if (pdf <= 0.0f) continue;  // outside the disc in a rim cell: no sample
      REQUIRE(std::abs(glm::length(d) - 1.0f) < 1e-5f);
      REQUIRE(sky.pdf(d) == Approx(pdf).epsilon(1e-3));
      estimate += luminance(sky.radiance(d)) / pdf;
      if (d.y < 0.0f) lower_share += 1.0;
    }
    estimate /= n;
    INFO("ground " << ground << ": estimate " << estimate << ", quadrature " << reference);
    CHECK(estimate == Approx(reference).epsilon(0.01));
    CHECK(sky.mean_luminance() == Approx(reference / (4.0 * M_PI)).epsilon(0.01));
    // Below an opaque ground only a token share of the samples go down.
    if (ground) {
      CHECK(lower_share / n < 0.05);
    } else {
      CHECK(lower_share / n > 0.2);
    }
  }
}

TEST_CASE(
    "the upward density is radiance x max(0, y): it integrates to 1 over the upper "
    "hemisphere and estimates the irradiance of a surface facing +y") {
  const Sky plain(test_daylight());
  // E = ∫ L max(0, y) dω, independently by quadrature.
  const double reference = quadrature(
      [&](const Vec3f& d) { return luminance(plain.radiance(d)) * std::max(d.y, 0.0f); });
  for (bool ground : {false, true}) {
    const Sky sky(test_daylight(), ground);
    const double upper = quadrature(
        [&](const Vec3f& d) { return d.y > 0.0f ? sky.pdf(d, SkyDensity::RadianceUp) : 0.0f; });
    const double lower = quadrature(
        [&](const Vec3f& d) { return d.y < 0.0f ? sky.pdf(d, SkyDensity::RadianceUp) : 0.0f; });
    double estimate = 0.0;
    int rejected = 0;
    const int n = 1 << 16;
    for (int i = 0; i < n; ++i) {
      Sampler sampler(7, 0, static_cast<uint32_t>(i));
      float pdf = 0.0f;
      Color radiance;
      const Vec3f d = sky.sample(sampler.next_2d(), &pdf, &radiance, SkyDensity::RadianceUp);
      if (!(pdf > 0.0f)) {
        ++rejected;
        continue;
      }
      REQUIRE(d.y > 0.0f);  // nothing below the horizon
      REQUIRE(sky.pdf(d, SkyDensity::RadianceUp) == Approx(pdf).epsilon(1e-3));
      estimate += luminance(radiance) * d.y / pdf;
    }
    estimate /= n;
    const double share = static_cast<double>(rejected) / n;
    INFO("ground " << ground << ": upper " << upper << ", lower " << lower << ", rejected " << share
                   << ", estimate " << estimate << ", quadrature " << reference);
    CHECK(lower == 0.0);
    CHECK(share < 0.05);
    CHECK(upper == Approx(1.0 - share).margin(0.003));
    CHECK(estimate == Approx(reference).epsilon(0.01));
  }
}

TEST_CASE("under a uniform sky the upward density leaves a level surface almost no variance") {
  // A diffuse plane facing +y under radiance L: E = π L. Sampling ∝ solid angle (the
  // Radiance density of a uniform sky, 1/4π) gives the estimator 4π L max(0, y), of
  // relative standard deviation √(E[X²]/E² − 1) = √(16π²·(1/6)/π² − 1) = √(5/3). Sampling
  // ∝ max(0, y) would give exactly π L every time; the grid's cells are constant in y only
  // to within their size, so some is left, but a small fraction of that.
  SkySettings settings;
  settings.kind = SkyKind::Uniform;
  settings.uniform = Color(2.0f);
  const Sky sky(settings);
  const double expected = M_PI * 2.0;
  for (SkyDensity density : {SkyDensity::Radiance, SkyDensity::RadianceUp}) {
    double sum = 0.0, sum2 = 0.0;
    const int n = 1 << 16;
    for (int i = 0; i < n; ++i) {
      Sampler sampler(11, 0, static_cast<uint32_t>(i));
      float pdf = 0.0f;
      Color radiance;
      const Vec3f d = sky.sample(sampler.next_2d(), &pdf, &radiance, density);
      const double x = pdf > 0.0f ? luminance(radiance) * std::max(d.y, 0.0f) / pdf : 0.0;
      sum += x;
      sum2 += x * x;
    }
    const double mean = sum / n, relative_sd = std::sqrt(sum2 / n - mean * mean) / mean;
    INFO("density " << static_cast<int>(density) << ": mean " << mean << ", relative sd "
                    << relative_sd);
    CHECK(mean == Approx(expected).epsilon(0.01));
    if (density == SkyDensity::Radiance) {
      CHECK(relative_sd == Approx(std::sqrt(5.0 / 3.0)).epsilon(0.05));
    } else {
      CHECK(relative_sd < 0.1 * std::sqrt(5.0 / 3.0));
    }
  }
}

TEST_CASE("NEE picks the upward density only at vertices facing +y") {
  CHECK(sky_density_at({0.0f, 1.0f, 0.0f}) == SkyDensity::RadianceUp);
  // Tilted by 1°, a surface sees a sliver below the horizon, where the upward density is 0:
  // the general density, which reaches there.
  const float tilt = glm::radians(1.0f);
  CHECK(sky_density_at({std::sin(tilt), std::cos(tilt), 0.0f}) == SkyDensity::Radiance);
  CHECK(sky_density_at({0.0f, -1.0f, 0.0f}) == SkyDensity::Radiance);  // the ground from below
}
