// The sequence driver as a tracking shot and as a resumable job: the camera moves across
// the shutter with the figure it tracks, and --resume keeps a frame only if the same
// scene and settings made it (its metadata's fingerprint), so one folder reused for
// another walk is re-rendered, not mixed.
#include <sys/wait.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "raytrace/app/image_io.h"
#include "raytrace/app/scene_json.h"
#include "tests/support/shell_run.h"

namespace fs = std::filesystem;
using namespace walk::rt;

namespace {

const std::string kRender = std::string(WALK_BINARY_DIR) + "/walk-render";
const char* kTiny = " --size 32x18 --spp 1 --noise 0 --steps 1";

int run(const std::string& args) {
  return walk::testing::run_command(kRender + " " + args + " -q").status;
}

fs::path fresh_folder(const std::string& name) {
  return walk::testing::scratch_folder("walk-render-sequence", name);
}

SceneDesc dumped(const std::string& args, const fs::path& folder) {
  const fs::path json = folder / "scene.json";
  REQUIRE(run(args + " --dump-scene " + json.string() + " -o " + folder.string()) == 0);
  return read_scene_file(json.string()).scene;
}

float centre_x(const PoseDesc& pose) {
  float lo = 1e9f, hi = -1e9f;
  for (const SphereDesc& s : pose.spheres) {
    lo = std::min(lo, s.center.x - s.radius);
    hi = std::max(hi, s.center.x + s.radius);
  }
  for (const CapsuleDesc& c : pose.capsules) {
    lo = std::min({lo, c.a.x - c.radius, c.b.x - c.radius});
    hi = std::max({hi, c.a.x + c.radius, c.b.x + c.radius});
  }
  return 0.5f * (lo + hi);
}

}  // namespace

TEST_CASE("sequence: the tracking camera moves across the shutter with the figure") {
  const fs::path folder = fresh_folder("travel");
  // Frame 40 of one step is mid-stride, in the step state: the hips move forward.
  const SceneDesc desc =
      dumped("sequence --frames 40-40 --shutter 0.5" + std::string(kTiny), folder);
  REQUIRE(desc.poses.size() == 3);
  REQUIRE(desc.camera.travel.size() == 3);
  CHECK(desc.camera.travel[1] == Vec3f(0.0f));
  // The camera slides along the walk (x) only, forward over the shutter, by what the figure's
  // box centre moves between the shutter's ends (the figure is what it tracks).
  const Vec3f open = desc.camera.travel[0], close = desc.camera.travel[2];
  CHECK(open.y == 0.0f);
  CHECK(open.z == 0.0f);
  CHECK(close.x > open.x);
  const float figure = centre_x(desc.poses[2]) - centre_x(desc.poses[0]);
  CHECK(figure > 0.0f);
  CHECK(close.x - open.x == Approx(figure).epsilon(0.15));
  // A closed shutter: no motion at all, so the still frames stay as they were.
  const SceneDesc sharp =
      dumped("sequence --frames 40-40 --shutter 0" + std::string(kTiny), fresh_folder("sharp"));
  CHECK(sharp.camera.travel.empty());
  CHECK(sharp.poses.size() == 1);
}

TEST_CASE("sequence --resume re-renders frames another walk left in the folder") {
  const fs::path folder = fresh_folder("other-walk");
  const std::string range = " --frames 0-2" + std::string(kTiny) + " -o " + folder.string();
  REQUIRE(run("sequence --figure snowman" + range) == 0);
  for (int f = 0; f <= 2; ++f) {
    const auto m = read_metadata((folder / ("frame_000" + std::to_string(f) + ".png")).string());
    REQUIRE(m.has_value());
    CHECK(m->at("walk:figure") == "snowman");
    CHECK(m->count("walk:fingerprint") == 1);
  }
  // The README's order: the snowman's sequence, then the monster's into the same folder.
  REQUIRE(run("sequence --resume" + range) == 0);
  for (int f = 0; f <= 2; ++f) {
    const auto m = read_metadata((folder / ("frame_000" + std::to_string(f) + ".png")).string());
    REQUIRE(m.has_value());
    CHECK(m->at("walk:figure") == "monster");
  }
  // The same command again keeps every frame (nothing rewritten).
  const auto before = fs::last_write_time(folder / "frame_0001.png");
  REQUIRE(run("sequence --resume" + range) == 0);
  CHECK(fs::last_write_time(folder / "frame_0001.png") == before);
  // So does the same walk under another shard split (frame 1 is shard 1/2's).
  REQUIRE(run("sequence --resume --shard 1/2" + range) == 0);
  CHECK(fs::last_write_time(folder / "frame_0001.png") == before);
  // Another seed changes the pixels, so the frames are made again.
  REQUIRE(run("sequence --resume --seed 3" + range) == 0);
  CHECK(fs::last_write_time(folder / "frame_0001.png") != before);
}
