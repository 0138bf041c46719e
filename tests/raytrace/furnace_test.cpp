// White furnace: an albedo-1 diffuse object under a uniform sky of radiance 1 reflects
// exactly what it receives, so every pixel is 1, however many bounces the light takes
// in the crease between the sphere and the capsule.
#include <catch2/catch.hpp>

#include "tests/support/test_scenes.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {
SceneDesc furnace(float albedo) {
  SceneDesc desc;
  desc.poses = {sphere_and_capsule()};
  desc.materials = {diffuse(Color(albedo))};
  desc.ground.enabled = false;
  desc.sky = uniform_sky(1.0f);
  desc.camera = looking_at({0.4f, 0.7f, 3.2f}, {0.4f, 0.6f, 0.0f});
  return desc;
}
}  // namespace

TEST_CASE("white furnace: albedo 1 under a uniform sky of 1 renders 1 everywhere") {
  const EmbreeDevice device;
  RenderSettings settings = tiny(256);
  settings.integrator.max_depth = 64;  // nothing may be cut off in the crease
  const RenderResult result = render_scene(device, furnace(1.0f), settings);
  // Noise bound: each pixel's estimate has σ ≲ 0.5/√256 ≈ 0.03; 0.12 is four of those.
  double worst = 0.0;
  for (const Color& c : result.image.color) {
    for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(double(c[k]) - 1.0));
  }
  CHECK(worst < 0.12);
  CHECK(mean_luminance(result.image) == Approx(1.0).margin(0.005));
}

TEST_CASE("grey furnace: the crease darkens an albedo-0.5 object below 1 but not below 0.5") {
  // The same scene with a grey surface is no longer flat: one bounce gives 0.5 and the
  // crease adds inter-reflection. This proves the test above could fail.
  const EmbreeDevice device;
  const RenderResult result = render_scene(device, furnace(0.5f), tiny(64));
  const double mean = mean_luminance(result.image);
  CHECK(mean < 0.95);
  CHECK(mean > 0.5);
}
