// Motion blur is sound: a blurred frame (instances with a transform per time step)
// equals, within noise, the average of sharp renders of the sub-frames in its shutter.
#include <catch2/catch.hpp>

#include "raytrace/motion.h"
#include "tests/support/test_scenes.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {

// A limb swinging 40° about its top while moving forward, and a ball rolling along.
std::vector<PoseDesc> swinging(int steps) {
  std::vector<PoseDesc> poses;
  for (int k = 0; k < steps; ++k) {
    const float f = static_cast<float>(k) / static_cast<float>(steps - 1);
    const float angle = glm::radians(-20.0f + 40.0f * f);
    PoseDesc pose;
    const Vec3f top{0.2f * f, 1.2f, 0.0f};
    pose.capsules.push_back(
        {top, top + 0.9f * Vec3f(std::sin(angle), -std::cos(angle), 0.0f), 0.12f, 0, 0});
    pose.spheres.push_back({{-0.6f + 0.4f * f, 0.25f, 0.2f}, 0.22f, 0, 1});
    poses.push_back(pose);
  }
  return poses;
}

SceneDesc scene_of(std::vector<PoseDesc> poses) {
  SceneDesc desc;
  desc.poses = std::move(poses);
  desc.materials = {diffuse(Color(0.3f))};
  desc.ground.enabled = false;
  desc.sky = uniform_sky(1.0f);
  desc.camera = looking_at({0.0f, 0.7f, 3.0f}, {0.0f, 0.7f, 0.0f}, 45.0f);
  return desc;
}

Image average(const std::vector<Image>& images) {
  Image out = images.front();
  for (size_t i = 0; i < out.color.size(); ++i) {
    Color sum(0.0f);
    for (const Image& im : images) sum += im.color[i];
    out.color[i] = sum / static_cast<float>(images.size());
  }
  return out;
}

double worst_block_difference(const Image& a, const Image& b, int block) {
  double worst = 0.0;
  for (int by = 0; by < a.height; by += block) {
    for (int bx = 0; bx < a.width; bx += block) {
      double sum = 0.0;
      for (int y = by; y < by + block; ++y) {
        for (int x = bx; x < bx + block; ++x) {
          sum += luminance(a.color[a.index(x, y)]) - luminance(b.color[b.index(x, y)]);
        }
      }
      worst = std::max(worst, std::abs(sum) / (block * block));
    }
  }
  return worst;
}

}  // namespace

TEST_CASE("a blurred frame equals the average of its sharp sub-frames") {
  const EmbreeDevice device;
  for (const int steps : {2, 3}) {
    const std::vector<PoseDesc> poses = swinging(steps);
    const Image blurred = render_scene(device, scene_of(poses), tiny(256, 48, 32)).image;
    constexpr int kSubFrames = 32;
    std::vector<Image> sharp;
    for (int i = 0; i < kSubFrames; ++i) {
      const float t = (static_cast<float>(i) + 0.5f) / kSubFrames;
      RenderSettings settings = tiny(8, 48, 32);
      settings.seed = 100 + static_cast<uint32_t>(i);
      sharp.push_back(render_scene(device, scene_of({pose_at(poses, t)}), settings).image);
    }
    const Image reference = average(sharp);
    const Image middle =
        render_scene(device, scene_of({pose_at(poses, 0.5f)}), tiny(256, 48, 32)).image;
    INFO(steps << " time steps");
    // 4×4 blocks average away most noise (σ ≈ 0.01 there).
    CHECK(worst_block_difference(blurred, reference, 4) < 0.04);
    // …while the sharp middle frame is clearly different: the test can fail.
    CHECK(worst_block_difference(middle, reference, 4) > 0.1);
  }
}

TEST_CASE("pose_at interpolates rigidly: limb lengths hold between time steps") {
  const std::vector<PoseDesc> poses = swinging(2);
  for (const float t : {0.0f, 0.25f, 0.5f, 0.9f, 1.0f}) {
    const CapsuleDesc c = pose_at(poses, t).capsules[0];
    CHECK(glm::length(c.b - c.a) == Approx(0.9f).epsilon(1e-5));
  }
  const CapsuleDesc end = pose_at(poses, 1.0f).capsules[0];
  CHECK(glm::length(end.b - poses[1].capsules[0].b) < 1e-5f);
}
