// Determinism: the image depends on the seed alone, never on the thread count or run.
#include <catch2/catch.hpp>
#include <cstring>

#include "raytrace/app/palette.h"
#include "tests/support/test_scenes.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {
SceneDesc sunny_scene() {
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
  return desc;
}

Image render_threads(int threads, uint32_t seed) {
  const EmbreeDevice device;
  const SceneDesc desc = sunny_scene();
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

TEST_CASE("the same seed twice gives the same bytes, another seed does not") {
  const Image a = render_threads(2, 3);
  CHECK(same_bytes(a, render_threads(2, 3)));
  CHECK_FALSE(same_bytes(a, render_threads(2, 4)));
}

// The integrator traces a batch of paths bounce by bounce, in Embree packets. Each path
// draws from its own sampler in its own order, so a path traced in a batch of 512 must
// be the path traced alone, to the bit: batching changes no image.
TEST_CASE("a path traced in a batch equals the path traced alone") {
  const EmbreeDevice device;
  const SceneDesc desc = sunny_scene();
  const Scene scene(device, desc);
  const Lights lights = make_lights(desc);
  const Camera camera(desc.camera, 40, 24);
  const Integrator integrator(scene, lights, IntegratorSettings{});
  std::vector<Ray> rays;
  std::vector<Sampler> batch_samplers, alone_samplers;
  for (uint32_t i = 0; i < 512; ++i) {
    const uint32_t pixel = (i * 7919u) % (40 * 24);
    const Vec2f film{static_cast<float>(pixel % 40) + 0.5f, static_cast<float>(pixel / 40) + 0.5f};
    rays.push_back(camera.generate(film, Vec2f(0.5f), 0.5f));
    batch_samplers.emplace_back(5u, pixel, i / 7);
    alone_samplers.emplace_back(5u, pixel, i / 7);
  }
  std::vector<Color> batched(rays.size());
  RayStats batch_stats, alone_stats;
  PathWorkspace workspace;
  integrator.radiance(rays, batch_samplers, batched, {}, batch_stats, workspace);
  int identical = 0;
  double total = 0.0;
  for (size_t i = 0; i < rays.size(); ++i) {
    const Color alone = integrator.radiance(rays[i], alone_samplers[i], nullptr, alone_stats);
    identical += alone == batched[i];
    total += luminance(alone);
  }
  CHECK(total / 512 > 0.05);  // the paths see light: the comparison means something
  CHECK(batch_stats.bounce > 300);
  CHECK(batch_stats.total() == alone_stats.total());
  CHECK(identical == 512);
}
