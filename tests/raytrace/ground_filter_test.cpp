// The ground's checker is box-filtered over a camera ray's footprint (Scene::shade_ground),
// footprint + t·spread wide where the ray meets it at distance t: a pinhole's footprint
// grows with distance, an orthographic camera's parallel rays keep one pixel's width.
// Checked against the box filter's closed form at a point near a checker edge.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "tests/support/test_scenes.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();

// The checker (1 m cells: edges at whole metres) straight below (x, z), seen from `height`
// with the given footprint: the blend of the second material under it.
struct GroundProbe {
  GroundProbe() {
    desc.poses = {sphere_and_capsule()};  // the figure stands at the origin, far from x
    desc.materials = {diffuse(Color(0.2f)), diffuse(Color(0.8f))};
    desc.ground.checker_size = 1.0f;
    desc.ground.material_a = 0;
    desc.ground.material_b = 1;
  }
  float blend(float height, float footprint, float spread) const {
    const Scene scene(device, desc);
    Ray ray{{kX, height, kZ}, {0.0f, -1.0f, 0.0f}, kInfinity, 0.5f, spread, footprint};
    const auto hit = scene.intersect(ray);
    REQUIRE(hit.has_value());
    REQUIRE(hit->kind == SurfaceKind::Ground);
    REQUIRE(hit->t == Approx(height));
    return hit->blend;
  }
  // 5 cm past the edge at x = −3, in the middle of a cell along z.
  static constexpr float kX = -2.95f, kZ = -2.5f;
  EmbreeDevice device;
  SceneDesc desc;
};

// The box filter of width w over x: of [kX − w/2, kX + w/2], the share on the far side of
// the edge at −3 makes the square wave (±1 in a cell) average to ±(1 − 2 · share); mid-cell
// along z its factor is ±1, so the blend is 1/2 ± that average / 2.
float expected_offset(float w) {
  const float share = std::max(0.0f, w / 2 - 0.05f) / w;
  return 0.5f * (1.0f - 2.0f * share);
}

}  // namespace

TEST_CASE("ground checker: an orthographic footprint is one pixel wide near and far") {
  const GroundProbe probe;
  // A 0.2 m pixel: 0.05 m on one side of the edge, 0.15 m on the other.
  REQUIRE(expected_offset(0.2f) == Approx(0.25f));
  for (const float height : {0.5f, 1.0f, 40.0f}) {
    INFO("seen from " << height << " m");
    CHECK(std::abs(probe.blend(height, 0.2f, 0.0f) - 0.5f) == Approx(0.25f).margin(1e-4));
  }
}

TEST_CASE("ground checker: a pinhole's footprint grows with the distance") {
  const GroundProbe probe;
  // 0.2 m a metre: 0.05 m at 0.25 m (all in one cell: no blend), 0.2 m at 1 m, 0.8 m at 4 m.
  CHECK(std::abs(probe.blend(0.25f, 0.0f, 0.2f) - 0.5f) == Approx(0.5f).margin(1e-4));
  CHECK(std::abs(probe.blend(1.0f, 0.0f, 0.2f) - 0.5f) == Approx(0.25f).margin(1e-4));
  CHECK(std::abs(probe.blend(4.0f, 0.0f, 0.2f) - 0.5f) ==
        Approx(expected_offset(0.8f)).margin(1e-4));
  CHECK(expected_offset(0.8f) == Approx(0.0625f));  // (0.45 − 0.35) / 0.8 / 2
}
