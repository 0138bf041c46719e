// The film's depth layer: the mean distance of the camera samples that hit something, and
// +infinity where none did (OpenEXR's Z of an empty pixel: behind everything).
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>

#include "tests/support/test_scenes.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {

// A grey diffuse sphere of radius 0.5 at the origin under a uniform sky of 1, no ground,
// seen from 3 m along +z through a 20° lens: the middle pixels see the sphere, the
// corners only sky.
SceneDesc sphere_under_sky() {
  SceneDesc desc;
  PoseDesc pose;
  pose.spheres.push_back({{0.0f, 0.0f, 0.0f}, 0.5f, 0, 0});
  desc.poses = {pose};
  desc.materials = {diffuse(Color(0.5f))};
  desc.ground.enabled = false;
  desc.sky = uniform_sky(1.0f);
  desc.camera = looking_at({0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, 0.0f}, 20.0f);
  return desc;
}

}  // namespace

TEST_CASE("renderer: depth is the distance to the first hit, +infinity for the sky") {
  const SceneDesc desc = sphere_under_sky();
  const EmbreeDevice device;
  const RenderResult result = render_scene(device, desc, tiny(8));
  const Image& image = result.image;
  // The pixel beside the centre looks at the sphere's near pole, 3 − 0.5 away; its samples
  // lie about a pixel (0.015 rad) off the axis, where the sphere is 7.5 θ² ≈ 0.002 further.
  const float centre = image.depth[size_t(12) * 24 + 12];
  CHECK(centre == Approx(2.5f).margin(0.003f));
  // The corner is 13.9° off the axis, the sphere's edge 9.6°: only sky.
  CHECK(image.depth[0] == std::numeric_limits<float>::infinity());
  CHECK(image.depth[size_t(24) * 24 - 1] == std::numeric_limits<float>::infinity());
  // No pixel is 0 or NaN: a hit is finite and positive, a miss is +infinity.
  for (const float d : image.depth) {
    CHECK(d > 0.0f);
    CHECK_FALSE(std::isnan(d));
  }
}

TEST_CASE("renderer: adaptive sampling stops the sky at --min-spp and samples the sphere on") {
  // A diffuse sphere under a uniform sky of 1: a sky pixel sees exactly 1 in every sample,
  // so its halves agree and it stops at min_spp; the sphere's pixels gather the sky over
  // a hemisphere, noisy at any count, and with a tiny target the noisiest of them run to
  // the cap (the quieter ones may stop before it, below the image's error at the cap).
  const SceneDesc desc = sphere_under_sky();
  const EmbreeDevice device;
  RenderSettings settings = tiny(64);
  settings.noise_target = 1e-4f;
  settings.min_spp = 8;
  const RenderResult adaptive = render_scene(device, desc, settings);
  const Image& image = adaptive.image;
  CHECK(image.samples[0] == 8);  // the corner: sky only (see the depth test above)
  CHECK(image.color[0].g == 1.0f);
  CHECK(image.samples[size_t(12) * 24 + 12] > 8);  // the sphere's middle
  CHECK(*std::max_element(image.samples.begin(), image.samples.end()) == 64);
  CHECK(adaptive.spp == 64);
  // Fewer samples in all than --noise 0, which takes 64 everywhere.
  CHECK(adaptive.camera_samples < uint64_t(64) * 24 * 24);
  CHECK(adaptive.camera_samples > uint64_t(8) * 24 * 24);
}
