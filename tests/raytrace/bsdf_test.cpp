// The three BSDFs, tested as pbrt-v4 tests its own: sampled directions against the
// density the BSDF reports (χ²), the density integrating to what the sampler keeps,
// energy (a white furnace per lobe), reciprocity, and the sample's value against eval.
#include <catch2/catch.hpp>
#include <random>

#include "chi_square.h"
#include "raytrace/bsdf.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {

struct Case {
  const char* name;
  Bsdf bsdf;
};

std::vector<Case> cases() {
  return {{"diffuse", Bsdf(BsdfKind::Diffuse, Color(0.7f, 0.5f, 0.3f), 0.5f)},
          {"plastic rough 0.5", Bsdf(BsdfKind::Plastic, Color(0.6f, 0.2f, 0.1f), 0.5f)},
          {"plastic rough 0.8, white", Bsdf(BsdfKind::Plastic, Color(1.0f), 0.8f)},
          {"metal rough 0.4", Bsdf(BsdfKind::Metal, Color(0.9f, 0.6f, 0.3f), 0.4f)},
          {"metal rough 0.8", Bsdf(BsdfKind::Metal, Color(1.0f), 0.8f)}};
}

// Views from near the normal to near grazing, off the frame's axes.
std::vector<Vec3f> views() {
  std::vector<Vec3f> out;
  for (const float degrees : {5.0f, 40.0f, 75.0f}) {
    const float t = glm::radians(degrees);
    out.push_back(glm::normalize(Vec3f(std::sin(t) * 0.8f, std::sin(t) * 0.6f, std::cos(t))));
  }
  return out;
}

struct Sampled {
  std::vector<double> counts;
  int kept = 0;
};

Sampled sample_bins(const Bsdf& bsdf, const Vec3f& wo, const SphereBins& bins, int n,
                    uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  Sampled s{std::vector<double>(bins.size(), 0.0)};
  for (int k = 0; k < n; ++k) {
    const float u_lobe = uniform(rng);
    const Vec2f u(uniform(rng), uniform(rng));
    if (BsdfSample sample; bsdf.sample(wo, u_lobe, u, sample)) {
      s.counts[bins.bin_of(sample.wi)] += 1.0;
      ++s.kept;
    }
  }
  return s;
}

}  // namespace

TEST_CASE("bsdf: sampled directions follow the reported pdf (chi-square)") {
  const SphereBins bins;
  constexpr int kSamples = 400000;
  uint32_t seed = 1;
  for (const Case& c : cases()) {
    for (const Vec3f& wo : views()) {
      INFO(c.name << ", wo.z = " << wo.z);
      const Sampled sampled = sample_bins(c.bsdf, wo, bins, kSamples, seed++);
      const auto expected =
          bins.expected([&](const Vec3f& wi) { return c.bsdf.pdf(wo, wi); }, kSamples);
      CHECK(chi_square_p_value(sampled.counts, expected) > 1e-4);
    }
  }
}

TEST_CASE("bsdf: chi-square catches a sampler that draws another density") {
  // The test above could fail: the rough-0.8 metal's samples against the rough-0.5 one's
  // density are rejected.
  const SphereBins bins;
  constexpr int kSamples = 400000;
  const Bsdf drawn(BsdfKind::Metal, Color(1.0f), 0.8f), claimed(BsdfKind::Metal, Color(1.0f), 0.7f);
  const Vec3f wo = views()[1];
  const Sampled sampled = sample_bins(drawn, wo, bins, kSamples, 99);
  const auto expected =
      bins.expected([&](const Vec3f& wi) { return claimed.pdf(wo, wi); }, kSamples);
  CHECK(chi_square_p_value(sampled.counts, expected) < 1e-4);
}

TEST_CASE("bsdf: the pdf integrates to the fraction of samples kept (1 for diffuse)") {
  constexpr int kSamples = 200000;
  for (const Case& c : cases()) {
    for (const Vec3f& wo : views()) {
      INFO(c.name << ", wo.z = " << wo.z);
      const double integral = integrate_sphere([&](const Vec3f& wi) { return c.bsdf.pdf(wo, wi); });
      const double kept =
          sample_bins(c.bsdf, wo, SphereBins{}, kSamples, 5).kept / double(kSamples);
      CHECK(integral <= 1.0 + 2e-3);
      // A binomial fraction of 2e5 has σ ≤ 1.2e-3.
      CHECK(integral == Approx(kept).margin(5e-3));
    }
  }
  const Bsdf diffuse(BsdfKind::Diffuse, Color(0.5f), 0.5f);
  CHECK(integrate_sphere([&](const Vec3f& wi) { return diffuse.pdf(views()[2], wi); }) ==
        Approx(1.0).epsilon(1e-3));
}

TEST_CASE("bsdf: white furnace: albedo at most 1, exactly 1 for a white Lambertian") {
  for (const Case& c : cases()) {
    for (const Vec3f& wo : views()) {
      INFO(c.name << ", wo.z = " << wo.z);
      // ∫ f cos θi dω by quadrature, independent of the sampler.
      const double albedo = integrate_sphere([&](const Vec3f& wi) {
        return wi.z > 0.0f ? double(max_component(c.bsdf.eval(wo, wi))) * wi.z : 0.0;
      });
      CHECK(albedo <= 1.0 + 1e-3);
      CHECK(albedo > 0.1);
    }
  }
  const Bsdf white(BsdfKind::Diffuse, Color(1.0f), 0.5f);
  for (const Vec3f& wo : views()) {
    const double albedo = integrate_sphere(
        [&](const Vec3f& wi) { return wi.z > 0.0f ? double(white.eval(wo, wi).g) * wi.z : 0.0; });
    CHECK(albedo == Approx(1.0).epsilon(1e-3));
  }
}

TEST_CASE("bsdf: the sampler's estimate f cos / pdf agrees with the quadrature albedo") {
  // The sample's f and pdf must be those of eval and pdf, or the estimator is biased.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (const Case& c : cases()) {
    for (const Vec3f& wo : views()) {
      INFO(c.name << ", wo.z = " << wo.z);
      const double albedo = integrate_sphere([&](const Vec3f& wi) {
        return wi.z > 0.0f ? double(c.bsdf.eval(wo, wi).r) * wi.z : 0.0;
      });
      constexpr int kSamples = 200000;
      double sum = 0.0;
      for (int k = 0; k < kSamples; ++k) {
        const float u_lobe = uniform(rng);
        const Vec2f u(uniform(rng), uniform(rng));
        BsdfSample s;
        if (!c.bsdf.sample(wo, u_lobe, u, s)) continue;
        if (k < 200) {  // per-sample checks are slow in Catch2; the first ones will do
          CHECK(s.pdf == Approx(c.bsdf.pdf(wo, s.wi)).epsilon(1e-3));
          CHECK(s.f.r == Approx(c.bsdf.eval(wo, s.wi).r).epsilon(1e-3));
        }
        sum += s.f.r * s.wi.z / s.pdf;
      }
      CHECK(sum / kSamples == Approx(albedo).epsilon(0.01));
    }
  }
}

TEST_CASE("bsdf: reciprocity f(wo, wi) = f(wi, wo)") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (const Case& c : cases()) {
    for (int k = 0; k < 2000; ++k) {
      const Vec3f wo = sample_cosine_hemisphere({uniform(rng), uniform(rng)});
      const Vec3f wi = sample_cosine_hemisphere({uniform(rng), uniform(rng)});
      if (wo.z < 1e-3f || wi.z < 1e-3f) continue;
      const Color a = c.bsdf.eval(wo, wi), b = c.bsdf.eval(wi, wo);
      INFO(c.name);
      for (int ch = 0; ch < 3; ++ch) CHECK(a[ch] == Approx(b[ch]).epsilon(1e-4).margin(1e-7));
    }
  }
}

TEST_CASE("bsdf: eval_pdf gives eval and pdf, no light below the surface") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
  for (const Case& c : cases()) {
    for (int k = 0; k < 500; ++k) {
      const Vec3f wo = sample_uniform_sphere({uniform(rng), uniform(rng)});
      const Vec3f wi = sample_uniform_sphere({uniform(rng), uniform(rng)});
      float pdf = -1.0f;
      const Color f = c.bsdf.eval_pdf(wo, wi, &pdf);
      INFO(c.name);
      CHECK(pdf == Approx(c.bsdf.pdf(wo, wi)).epsilon(1e-4).margin(1e-7));
      CHECK(f.g == Approx(c.bsdf.eval(wo, wi).g).epsilon(1e-4).margin(1e-7));
      if (wo.z <= 0.0f || wi.z <= 0.0f) {
        CHECK(is_black(f));
        CHECK(pdf == 0.0f);
      }
    }
  }
}

TEST_CASE("bsdf: regularizing raises a glossy lobe's roughness and leaves diffuse alone") {
  const Vec3f wo = views()[0];
  const Vec3f mirror(-wo.x, -wo.y, wo.z);
  const Bsdf sharp(BsdfKind::Metal, Color(1.0f), 0.2f);
  const Bsdf blurred = sharp.regularized(0.3f);
  // A rougher lobe is lower at its peak and wider off it.
  CHECK(blurred.eval(wo, mirror).r < 0.5f * sharp.eval(wo, mirror).r);
  const Bsdf diffuse(BsdfKind::Diffuse, Color(0.5f), 0.2f);
  CHECK(diffuse.regularized(0.3f).eval(wo, mirror).r == diffuse.eval(wo, mirror).r);
  const Bsdf rough(BsdfKind::Metal, Color(1.0f), 0.8f);  // α = 0.64 > 0.3: unchanged
  CHECK(rough.regularized(0.3f).eval(wo, mirror).r == rough.eval(wo, mirror).r);
}
