// Determinism: the image depends on the seed alone, never on the thread count or run.
#include <catch2/catch.hpp>
#include <cstring>

#include "test_scenes.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {
Image render_threads(int threads, uint32_t seed) {
  const EmbreeDevice device;
  SceneDesc desc;
  desc.poses = {sphere_and_capsule(0)};
  desc.materials = figure_palette(walk::FigureKind::Monster);
  desc.ground.material_a = kGroundMaterialA;
  desc.ground.material_b = kGroundMaterialB;
  SunLight sun;
  sun.direction = glm::normalize(Vec3f(0.3f, 0.7f, 0.5f));
  desc.sun = sun;
  desc.sky.sun_direction = sun.direction;
  desc.sky.scale = 0.03f;
  desc.camera = looking_at({0.0f, 1.0f, 4.0f}, {0.3f, 0.5f, 0.0f});
  RenderSettings settings = tiny(8, 40, 24);  // tiles of 16 do not divide 40×24: edges too
  settings.threads = threads;
  settings.seed = seed;
  settings.noise_target = 0.05f;  // adaptive sampling must not break it either
  settings.min_spp = 4;
  return render_scene(device, desc, settings).image;
}

bool same_bytes(const Image& a, const Image& b) {
  return a.color.size() == b.color.size() &&
         std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(Color)) == 0 &&
         a.samples == b.samples;
}
}  // namespace

TEST_CASE("1 thread and 2 threads give bit-identical images") {
  CHECK(same_bytes(render_threads(1, 3), render_threads(2, 3)));
}

TEST_CASE("the same seed twice gives the same bytes; another seed does not") {
  const Image a = render_threads(2, 3);
  CHECK(same_bytes(a, render_threads(2, 3)));
  CHECK_FALSE(same_bytes(a, render_threads(2, 4)));
}
