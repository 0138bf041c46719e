// Radiance with a closed form: a Lambertian plane under a uniform sky reflects
// albedo × L_sky; under the sun alone it reflects albedo/π × E × cos θ.
#include <catch2/catch.hpp>
#include <numbers>

#include "tests/support/test_scenes.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {
SceneDesc plane(float albedo) {
  SceneDesc desc;
  desc.materials = {diffuse(Color(albedo))};
  desc.ground.checker_size = 0.0f;
  desc.camera = looking_at({0.0f, 2.0f, 0.0f}, {0.0f, 0.0f, 0.0f});
  return desc;
}
}  // namespace

TEST_CASE("a Lambertian plane under a uniform sky has radiance albedo × L_sky") {
  const EmbreeDevice device;
  SceneDesc desc = plane(0.5f);
  desc.sky = uniform_sky(0.8f);
  const RenderResult result = render_scene(device, desc, tiny(64, 16, 16));
  for (const Color& c : result.image.color)
    REQUIRE(c.g == Approx(0.4f).margin(0.08));  // ~4σ of one pixel at 64 spp
  CHECK(mean_luminance(result.image) == Approx(0.4).margin(0.002));
}

TEST_CASE("a Lambertian plane under the sun has radiance albedo/π × E × cos θ") {
  const EmbreeDevice device;
  for (const float elevation_degrees : {60.0f, 25.0f}) {
    SceneDesc desc = plane(0.5f);
    desc.sky = uniform_sky(0.0f);
    const float elevation = glm::radians(elevation_degrees);
    SunLight sun;
    sun.direction = {std::cos(elevation), std::sin(elevation), 0.0f};
    sun.irradiance = Color(2.0f);
    sun.angular_radius = glm::radians(0.5f);
    desc.sun = sun;
    const RenderResult result = render_scene(device, desc, tiny(16, 16, 16));
    const double expected =
        0.5 / std::numbers::pi * 2.0 * std::sin(elevation);  // cos θ from the normal
    INFO("sun elevation " << elevation_degrees);
    CHECK(mean_luminance(result.image) == Approx(expected).epsilon(0.002));
  }
}

TEST_CASE("eval_pdf agrees with eval and pdf for every BSDF kind") {
  const Bsdf bsdfs[] = {Bsdf(BsdfKind::Diffuse, Color(0.6f, 0.5f, 0.4f), 0.5f),
                        Bsdf(BsdfKind::Plastic, Color(0.3f, 0.6f, 0.2f), 0.4f),
                        Bsdf(BsdfKind::Metal, Color(0.9f, 0.7f, 0.3f), 0.2f),
                        Bsdf(BsdfKind::Metal, Color(0.9f), 0.0f)};
  for (const Bsdf& bsdf : bsdfs) {
    for (int i = 0; i < 64; ++i) {
      for (int j = 0; j < 64; ++j) {
        const Vec3f wo = sample_uniform_sphere(
            {(static_cast<float>(i) + 0.5f) / 64.0f, 0.37f + 0.01f * static_cast<float>(j)});
        const Vec3f wi = sample_uniform_sphere(
            {(static_cast<float>(j) + 0.5f) / 64.0f, 0.11f + 0.013f * static_cast<float>(i)});
        float pdf;
        const Color f = bsdf.eval_pdf(wo, wi, &pdf);
        const Color f_ref = bsdf.eval(wo, wi);
        const float pdf_ref = bsdf.pdf(wo, wi);
        for (int c = 0; c < 3; ++c) REQUIRE(f[c] == Approx(f_ref[c]).epsilon(1e-4).margin(1e-7));
        REQUIRE(pdf == Approx(pdf_ref).epsilon(1e-4).margin(1e-7));
      }
    }
  }
}

TEST_CASE("the polynomial cos and sin of 2πu match libm") {
  for (int i = 0; i <= 4096; ++i) {
    const float u = static_cast<float>(i) / 4096.0f;
    const Vec2f cs = cos_sin_2pi(u);
    REQUIRE(cs.x == Approx(std::cos(2.0 * std::numbers::pi * u)).margin(3e-7));
    REQUIRE(cs.y == Approx(std::sin(2.0 * std::numbers::pi * u)).margin(3e-7));
  }
}
