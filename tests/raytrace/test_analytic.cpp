// Radiance with a closed form: a Lambertian plane under a uniform sky reflects
// albedo × L_sky; under the sun alone it reflects albedo/π × E × cos θ.
#include <catch2/catch.hpp>

#include "test_scenes.h"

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
    const double expected = 0.5 / walk::kPi * 2.0 * std::sin(elevation);  // cos θ from the normal
    INFO("sun elevation " << elevation_degrees);
    CHECK(mean_luminance(result.image) == Approx(expected).epsilon(0.002));
  }
}
