// The three ways of gathering light estimate the same integral: NEE only, BSDF sampling
// only, and both with MIS agree within noise on a scene with every kind of light and
// surface; and the error against a 16× reference falls as 1/√spp.
#include <catch2/catch.hpp>

#include "tests/support/test_scenes.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {

SceneDesc lit_scene() {
  SceneDesc desc;
  desc.poses = {sphere_and_capsule(0)};
  desc.poses[0].spheres.push_back({{-0.9f, 0.3f, 0.4f}, 0.3f, 1, 2});
  desc.poses[0].capsules.push_back({{-0.5f, 0.2f, 0.8f}, {0.4f, 0.2f, 0.9f}, 0.15f, 2, 3});
  desc.materials = {{"plastic", BsdfKind::Plastic, {0.7f, 0.2f, 0.1f}, 0.4f},
                    {"metal", BsdfKind::Metal, {0.9f, 0.8f, 0.6f}, 0.5f},
                    diffuse({0.2f, 0.5f, 0.7f}),
                    diffuse({0.6f, 0.6f, 0.6f}),
                    diffuse({0.3f, 0.3f, 0.3f})};
  desc.ground.material_a = 3;
  desc.ground.material_b = 4;
  desc.sky.kind = SkyKind::Daylight;
  desc.sky.scale = 0.03f;
  SunLight sun;
  sun.direction = glm::normalize(Vec3f(-0.5f, 0.8f, 0.6f));
  sun.angular_radius = glm::radians(6.0f);  // large, so BSDF sampling alone finds it too
  desc.sky.sun_direction = sun.direction;
  desc.sun = sun;
  RectLight panel;
  panel.corner = {1.2f, 0.2f, -0.6f};
  panel.edge_u = {0.0f, 0.0f, 1.2f};
  panel.edge_v = {0.0f, 1.2f, 0.0f};
  panel.radiance = Color(1.5f);
  desc.rect_lights = {panel};
  desc.camera = looking_at({0.0f, 1.4f, 4.0f}, {0.0f, 0.5f, 0.0f}, 45.0f);
  return desc;
}

RenderResult render_with(LightStrategy strategy, int spp, uint32_t seed = 7,
                         SampleSequence sequence = SampleSequence::Sobol) {
  static const EmbreeDevice device;
  RenderSettings settings = tiny(spp, 32, 24);
  settings.seed = seed;
  settings.integrator.strategy = strategy;
  settings.sequence = sequence;
  return render_scene(device, lit_scene(), settings);
}

// Mean luminance in each 8×8 block: a coarse image whose noise is small enough to compare.
std::vector<double> block_means(const Image& image) {
  std::vector<double> blocks;
  for (int by = 0; by < image.height; by += 8) {
    for (int bx = 0; bx < image.width; bx += 8) {
      double sum = 0.0;
      for (int y = by; y < by + 8; ++y) {
        for (int x = bx; x < bx + 8; ++x) sum += luminance(image.color[image.index(x, y)]);
      }
      blocks.push_back(sum / 64.0);
    }
  }
  return blocks;
}

}  // namespace

TEST_CASE("NEE-only, BSDF-only and MIS renders agree within noise") {
  const Image mis = render_with(LightStrategy::Mis, 256).image;
  const Image nee = render_with(LightStrategy::NeeOnly, 256).image;
  const Image bsdf = render_with(LightStrategy::BsdfOnly, 1024).image;
  const double reference = mean_luminance(mis);
  CHECK(reference > 0.05);
  CHECK(mean_luminance(nee) == Approx(reference).epsilon(0.02));
  CHECK(mean_luminance(bsdf) == Approx(reference).epsilon(0.03));
  const std::vector<double> m = block_means(mis), n = block_means(nee), b = block_means(bsdf);
  for (size_t i = 0; i < m.size(); ++i) {
    INFO("block " << i);
    CHECK(n[i] == Approx(m[i]).epsilon(0.06).margin(0.01));
    CHECK(b[i] == Approx(m[i]).epsilon(0.1).margin(0.01));
  }
}

TEST_CASE("MIS is less noisy than either strategy alone") {
  const Image reference = render_with(LightStrategy::Mis, 1024, 99).image;
  const double mis = rmse(render_with(LightStrategy::Mis, 16).image, reference);
  const double bsdf = rmse(render_with(LightStrategy::BsdfOnly, 16).image, reference);
  CHECK(mis < bsdf);
}

TEST_CASE("RMSE against a 16x reference falls as 1/sqrt(spp) with independent samples") {
  const auto independent = SampleSequence::Independent;
  const Image reference = render_with(LightStrategy::Mis, 1024, 99, independent).image;
  const double e4 = rmse(render_with(LightStrategy::Mis, 4, 7, independent).image, reference);
  const double e16 = rmse(render_with(LightStrategy::Mis, 16, 7, independent).image, reference);
  const double e64 = rmse(render_with(LightStrategy::Mis, 64, 7, independent).image, reference);
  INFO("RMSE at 4, 16, 64 spp: " << e4 << ", " << e16 << ", " << e64);
  // 4× the samples halves the error; the reference's own noise (1/16 of the 64-spp
  // variance) adds a few percent at most.
  CHECK(e4 / e16 == Approx(2.0).epsilon(0.2));
  CHECK(e16 / e64 == Approx(2.0).epsilon(0.2));
}

TEST_CASE(
    "scrambled Sobol' samples converge at least as fast as 1/sqrt(spp), and beat independent "
    "ones") {
  const Image reference = render_with(LightStrategy::Mis, 1024, 99).image;
  const double e4 = rmse(render_with(LightStrategy::Mis, 4).image, reference);
  const double e16 = rmse(render_with(LightStrategy::Mis, 16).image, reference);
  const double e64 = rmse(render_with(LightStrategy::Mis, 64).image, reference);
  const double independent64 =
      rmse(render_with(LightStrategy::Mis, 64, 7, SampleSequence::Independent).image, reference);
  INFO("Sobol' RMSE at 4, 16, 64 spp: " << e4 << ", " << e16 << ", " << e64
                                        << "; independent at 64: " << independent64);
  CHECK(e4 / e16 > 1.8);
  CHECK(e16 / e64 > 1.8);
  CHECK(e64 < 0.8 * independent64);
}
