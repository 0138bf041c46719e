// --dump-scene and --scene: a dumped scene reads back to the same JSON and renders bit for
// bit like the frame it came from; a corrupt file is one line naming the file, the line
// and column, the key path and what is allowed, exit status 2, and nothing written.
#include <sys/wait.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "raytrace/app/drivers.h"
#include "raytrace/app/image_io.h"
#include "raytrace/app/scene_json.h"
#include "solver/base/input_error.h"
#include "tests/support/shell_run.h"
#include "tests/support/test_scenes.h"

namespace fs = std::filesystem;
using namespace walk::rt;
using namespace walk::rt::test;

namespace {

const std::string kRender = std::string(WALK_BINARY_DIR) + "/walk-render";

fs::path fresh_folder(const std::string& name) {
  return walk::testing::scratch_folder("walk-scene-json-test", name);
}

using Outcome = walk::testing::ShellRun;
using walk::testing::is_one_line;
using walk::testing::read_text;

Outcome run(const std::string& args) {
  return walk::testing::run_command(kRender + " " + args + " -q");
}

// The still `walk-render still --figure stick --size 64x36` renders (mid-stride).
SceneDesc stick_still() {
  char arg0[] = "walk-render", arg1[] = "still", arg2[] = "--figure", arg3[] = "stick";
  char* argv[] = {arg0, arg1, arg2, arg3};
  const std::optional<RenderOptions> options = parse_options(4, argv);
  REQUIRE(options.has_value());
  return still_scene(*options, 64, 36);
}

// Every field of the schema away from its default: three time steps, a lens, a gradient
// sky, no sun, an area light, footprints, a name that needs escaping.
SceneDesc everything() {
  SceneDesc d;
  for (int k = 0; k < 3; ++k) {
    PoseDesc p = sphere_and_capsule(1);
    p.spheres[0].center.x += 0.05f * static_cast<float>(k);
    p.capsules[0].b.y -= 0.03f * static_cast<float>(k);
    d.poses.push_back(p);
  }
  d.materials = {{"quoted \"name\"\\", BsdfKind::Diffuse, Color(0.7f, 0.6f, 0.5f), 1.0f},
                 {"metal", BsdfKind::Metal, Color(0.9f, 0.8f, 0.3f), 0.21f},
                 {"plastic", BsdfKind::Plastic, Color(0.1f, 0.3f, 0.7f), 0.4f}};
  d.ground.height = -0.01f;
  d.ground.checker_size = 0.3f;
  d.ground.material_a = 0;
  d.ground.material_b = 2;
  d.ground.footprints = {{0.1f, -0.1f, 0.08f}, {0.6f, 0.1f, 0.08f}};
  d.sky.kind = SkyKind::Gradient;
  d.sky.zenith = Color(0.2f, 0.3f, 0.9f);
  d.sky.sun_direction = glm::normalize(Vec3f(0.3f, 0.8f, 0.1f));
  d.rect_lights.push_back(
      {{-1.0f, 0.5f, 1.0f}, {0.5f, 0.0f, 0.0f}, {0.0f, 0.5f, 0.0f}, Color(4.0f)});
  d.camera = looking_at({0.5f, 1.0f, 4.0f}, {0.3f, 0.5f, 0.0f});
  d.camera.aperture_radius = 0.02f;
  d.camera.focus_distance = 3.9f;
  d.camera.travel = {{-0.02f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {0.03f, 0.001f, 0.0f}};
  return d;
}

// A sharp scene of round numbers (each prints exactly), for the corrupt-file cases.
SceneDesc corruptible() {
  SceneDesc d = everything();
  d.poses = {d.poses.front()};
  d.poses[0].spheres.push_back({{1.0f, 0.25f, 0.5f}, 0.25f, 2, 2});
  d.materials[0].color = Color(0.625f, 0.5f, 0.375f);
  d.materials[0].roughness = 0.25f;
  d.materials[1].color = Color(0.875f, 0.75f, 0.25f);
  d.materials[1].roughness = 0.5f;
  d.materials[2].roughness = 0.75f;
  d.sky.kind = SkyKind::Daylight;
  d.sky.turbidity = 3.0f;
  SunLight sun;
  sun.direction = Vec3f(0.0f, 1.0f, 0.0f);
  d.sun = sun;
  d.camera = looking_at({0.5f, 1.0f, 4.0f}, {0.5f, 0.5f, 0.0f});
  return d;
}

bool same_image(const Image& a, const Image& b) {
  return a.color.size() == b.color.size() &&
         std::memcmp(a.color.data(), b.color.data(), a.color.size() * sizeof(Color)) == 0 &&
         a.samples == b.samples;
}

Image render_small(const SceneDesc& desc) {
  const EmbreeDevice device;
  RenderSettings s = tiny(4, 64, 36);
  s.integrator = beauty_integrator();
  return render_scene(device, desc, s).image;
}

// The message scene_from_json throws for `text`, or "" when it reads it.
std::string error_of(const std::string& text, const std::string& name = "bad.json") {
  try {
    scene_from_json(text, name);
  } catch (const walk::InputError& e) {
    return e.what();
  }
  return "";
}

// "LINE:COLUMN" of a byte offset, both from 1.
std::string line_column(const std::string& text, size_t offset) {
  const size_t line =
      1 + static_cast<size_t>(std::count(text.begin(), text.begin() + offset, '\n'));
  const size_t start = text.rfind('\n', offset == 0 ? 0 : offset - 1);
  const size_t column = start == std::string::npos || offset == 0 ? offset + 1 : offset - start;
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

TEST_CASE(
    "scene JSON round trip: dump, load, dump gives the same text (walk still and every field)") {
  for (const SceneDesc& desc : {stick_still(), everything()}) {
    const std::string once = scene_to_json(desc, 64, 36);
    const SceneFile file = scene_from_json(once, "once.json");
    CHECK(file.width == 64);
    CHECK(file.height == 36);
    CHECK(file.scene.poses.size() == desc.poses.size());
    CHECK(file.scene.materials.front().name == desc.materials.front().name);
    CHECK(scene_to_json(file.scene, file.width, file.height) == once);
  }
}

TEST_CASE("scene JSON: every float reads back bit for bit, one material or primitive a line") {
  const SceneDesc desc = everything();
  const std::string text = scene_to_json(desc, 64, 36);
  const SceneFile file = scene_from_json(text, "bits.json");
  auto same = [](const Vec3f& a, const Vec3f& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
  CHECK(same(file.scene.camera.eye, desc.camera.eye));
  REQUIRE(file.scene.camera.travel.size() == desc.camera.travel.size());
  for (size_t i = 0; i < desc.camera.travel.size(); ++i) {
    CHECK(same(file.scene.camera.travel[i], desc.camera.travel[i]));
  }
  REQUIRE(file.scene.materials.size() == desc.materials.size());
  for (size_t i = 0; i < desc.materials.size(); ++i) {
    CHECK(same(file.scene.materials[i].color, desc.materials[i].color));
    CHECK(file.scene.materials[i].roughness == desc.materials[i].roughness);
  }
  REQUIRE(file.scene.poses.size() == desc.poses.size());
  size_t primitives = 0;
  for (size_t k = 0; k < desc.poses.size(); ++k) {
    const PoseDesc &a = file.scene.poses[k], &b = desc.poses[k];
    REQUIRE(a.spheres.size() == b.spheres.size());
    REQUIRE(a.capsules.size() == b.capsules.size());
    for (size_t i = 0; i < b.spheres.size(); ++i) {
      CHECK(same(a.spheres[i].center, b.spheres[i].center));
      CHECK(a.spheres[i].radius == b.spheres[i].radius);
    }
    for (size_t i = 0; i < b.capsules.size(); ++i) {
      CHECK(same(a.capsules[i].a, b.capsules[i].a));
      CHECK(same(a.capsules[i].b, b.capsules[i].b));
    }
    primitives += b.spheres.size() + b.capsules.size();
  }
  // Each material and primitive opens its own line: "{" right after the indent.
  size_t records = 0;
  for (size_t at = text.find("\n"); at != std::string::npos; at = text.find("\n", at + 1)) {
    const size_t first = text.find_first_not_of(' ', at + 1);
    records += first != std::string::npos && text[first] == '{';
  }
  CHECK(records == desc.materials.size() + primitives + desc.poses.size() +
                       desc.ground.footprints.size() + desc.rect_lights.size());
}

TEST_CASE(
    "scene JSON round trip: the loaded scene renders bit-identical to the original (64x36, 4 "
    "spp)") {
  for (const SceneDesc& desc : {stick_still(), everything()}) {
    const SceneFile file = scene_from_json(scene_to_json(desc, 64, 36), "s.json");
    const Image original = render_small(desc);
    CHECK(same_image(original, render_small(file.scene)));
    // The comparison can fail: one changed float changes the image.
    SceneDesc moved = file.scene;
    moved.camera.eye.x += 1e-3f;
    CHECK_FALSE(same_image(original, render_small(moved)));
  }
}

TEST_CASE("scene JSON reader: optional keys take their documented defaults") {
  const SceneFile f = scene_from_json(R"({"schema": "walk-render-scene/1",
    "camera": {"eye": [0, 1, 5], "target": [0, 1, 0]},
    "materials": [{"kind": "diffuse", "color": [0.5, 0.5, 0.5]}],
    "time_steps": [{"spheres": [{"center": [0, 1, 0], "radius": 0.5, "material": 0}]}],
    "sky": {"kind": "uniform"}})",
                                      "min.json");
  CHECK(f.width == 1280);
  CHECK(f.height == 720);
  CHECK(f.scene.materials[0].roughness == 0.5f);
  CHECK(f.scene.camera.vfov_degrees == 30.0f);
  CHECK_FALSE(f.scene.ground.enabled);
  CHECK_FALSE(f.scene.sun.has_value());
  CHECK(f.scene.rect_lights.empty());
  CHECK(f.scene.poses.front().capsules.empty());
}

TEST_CASE(
    "scene JSON reader: a corrupt file is one line with file, line:column, key path and allowed "
    "range") {
  const std::string good = scene_to_json(corruptible(), 64, 36);
  struct Case {
    std::string find, replace;  // the first `find` in the good file becomes `replace`
    std::string marker;         // the message points at this part of `replace`…
    size_t shift;               // …this many bytes on
    std::vector<std::string> mentions;
  };
  const std::vector<Case> cases = {
      {"\"roughness\": 0.75}",
       "\"roughness\": 1.7}",
       "1.7",
       0,
       {"materials[2].roughness", "is 1.7", "allowed [0, 1]"}},
      {"\"radius\": 0.5,",
       "\"radius\": -0.2,",
       "-0.2",
       0,
       {"time_steps[0].spheres[0].radius", "allowed (0, 1000]"}},
      {"\"radius\": 0.5,",
       "\"radius\": 0,",
       "0",
       0,
       {"time_steps[0].spheres[0].radius", "is 0, out of range", "allowed (0, 1000]"}},
      {"\"radius\": 0.5,",
       "\"radius\": 1e999,",
       "1e999",
       0,
       {"time_steps[0].spheres[0].radius", "not a finite number"}},
      {"\"radius\": 0.5,",
       "\"radius\": NaN,",
       "NaN",
       0,
       {"time_steps[0].spheres[0].radius", "not valid JSON", "invalid literal"}},
      {"\"material\": 2,",
       "\"material\": 3,",
       "3",
       0,
       {"time_steps[0].spheres[1].material", "allowed [0, 2]", "materials, which has 3"}},
      {"\"material\": 2,",
       "\"material\": 1.5,",
       "1.5",
       0,
       {"time_steps[0].spheres[1].material", "not an integer", "[0, 2]"}},
      {"\"color\": [0.875,",
       "\"color\": [-0.875,",
       "-0.875",
       0,
       {"materials[1].color[0]", "allowed [0, 1]"}},
      {"\"color\": [0.875, 0.75, 0.25]",
       "\"color\": [0.875, 0.75]",
       "[",
       0,
       {"materials[1].color", "must be [r, g, b]", "not an array of 2"}},
      {"\"roughness\": 0.25}",
       "\"rougness\": 0.25}",
       "\"rougness\"",
       0,
       {"materials[0].rougness", "did you mean roughness?",
        "allowed: kind, color, name, roughness"}},
      {"{\"center\": [0, 0.5, 0], ",
       "{",
       "{",
       0,
       {"time_steps[0].spheres[0].center", "is missing", "requires center, radius, material"}},
      {"\"vfov_degrees\": 40",
       "\"vfov_degrees\": \"wide\"",
       "\"wide\"",
       0,
       {"camera.vfov_degrees", "must be a number in [1, 179]", "not a string"}},
      {"\"kind\": \"daylight\"",
       "\"kind\": \"daylite\"",
       "\"daylite\"",
       0,
       {"sky.kind", "allowed: uniform, gradient, daylight", "did you mean daylight?"}},
      {"\"turbidity\": 3", "\"turbidity\": 30", "30", 0, {"sky.turbidity", "allowed [2, 10]"}},
      {"\"direction\": [0, 1, 0]",
       "\"direction\": [0, 0.5, 0]",
       "[",
       0,
       {"sun.direction", "has length 0.5", "allowed a unit vector"}},
      {"\"enabled\": true,",
       "\"enabled\": true,,",
       ",,",
       1,
       {"ground", "not valid JSON", "expected string literal"}},
      {"\"schema\": \"walk-render-scene/1\"",
       "\"schema\": \"walk-render-scene/9\"",
       "\"walk-render-scene/9\"",
       0,
       {"schema", "allowed \"walk-render-scene/1\""}},
      {"\"camera\": {",
       "\"camra\": 1, \"camera\": {",
       "\"camra\"",
       0,
       {"camra", "did you mean camera?", "allowed: schema, camera"}},
      {"\"width\": 64",
       "\"width\": 64, \"width\": 65",
       "\"width\": 65",
       0,
       {"image.width", "given twice"}},
      {"\"width\": 64", "\"width\": 20000", "20000", 0, {"image.width", "allowed [1, 16384]"}},
      {"\"up\": [0, 1, 0]",
       "\"up\": [0, 0, 0]",
       "[0, 0, 0]",
       0,
       {"camera.up = [0, 0, 0]: is zero or too short", "not along the view"}},
      // Not zero in double, but its float cross product with the view underflows: this
      // reached Embree as NaN rays and aborted the process (issue 16).
      {"\"up\": [0, 1, 0]",
       "\"up\": [1e-30, 0, 0]",
       "[1e-30",
       0,
       {"camera.up = [1e-30, 0, 0]: is zero or too short (length 0)", "at least 0.001 long"}},
      {"\"up\": [0, 1, 0]",
       "\"up\": [0, -1, -8]",
       "[0, -1",
       0,
       {"camera.up = [0, -1, -8]: is along the view"}},
      {"\"radius\": 0.5,",
       "\"radius\": 1e-40,",
       "1e-40",
       0,
       {"time_steps[0].spheres[0].radius is 1e-40, too small for a float"}},
      {"\"edge_v\": [0, 0.5, 0]",
       "\"edge_v\": [1, 0, 0]",
       "[",
       0,
       {"rect_lights[0].edge_v", "no area"}},
  };
  REQUIRE(error_of(good).empty());
  for (const Case& c : cases) {
    INFO(c.find << "  ->  " << c.replace);
    const size_t at = good.find(c.find);
    REQUIRE(at != std::string::npos);
    std::string text = good;
    text.replace(at, c.find.size(), c.replace);
    const size_t offset = at + c.replace.find(c.marker) + c.shift;
    const std::string message = error_of(text, "walk/bad scene.json");
    INFO(message);
    CHECK(message.rfind("walk/bad scene.json:" + line_column(text, offset) + ": ", 0) == 0);
    for (const std::string& m : c.mentions) CHECK(message.find(m) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE(
    "scene JSON reader: structural problems (not an object, empty, truncated, time steps that "
    "disagree)") {
  CHECK(error_of("[1, 2]").rfind("bad.json:1:1: the file must hold one JSON object", 0) == 0);
  CHECK(error_of("").rfind("bad.json:1:1: not valid JSON", 0) == 0);
  const std::string good = scene_to_json(stick_still(), 64, 36);
  const std::string truncated = error_of(good.substr(0, good.rfind('\n', good.size() / 2)));
  INFO(truncated);
  CHECK(truncated.find("unexpected end of input") != std::string::npos);
  CHECK(truncated.find("time_steps[0]") != std::string::npos);
  CHECK(error_of(std::string(100, '[') + std::string(100, ']')).find("nests too deeply") !=
        std::string::npos);

  SceneDesc blurred = everything();
  blurred.poses[1].spheres[0].radius = 0.4f;
  const std::string radius = error_of(scene_to_json(blurred, 64, 36));
  CHECK(radius.find("time_steps[1].spheres[0].radius is 0.4") != std::string::npos);
  CHECK(radius.find("allowed 0.5") != std::string::npos);
  blurred = everything();
  blurred.poses[2].capsules.clear();
  const std::string count = error_of(scene_to_json(blurred, 64, 36));
  CHECK(count.find("time_steps[2].capsules has 0 capsules; allowed 1") != std::string::npos);
  blurred = everything();
  blurred.ground.material_b = 3;
  CHECK(error_of(scene_to_json(blurred, 64, 36)).find("ground.material_b is 3") !=
        std::string::npos);
}

TEST_CASE(
    "walk-render still --scene renders the dumped still pixel for pixel and dumps it unchanged") {
  const fs::path dir = fresh_folder("cli-round-trip");
  const std::string tiny_still = " --figure stick --size 64x36 --spp 4 --noise 0 --seed 3";
  REQUIRE(run("still" + tiny_still + " --dump-scene " + (dir / "a.json").string() + " -o " +
              (dir / "a.png").string())
              .status == 0);
  REQUIRE(run("still --scene " + (dir / "a.json").string() +
              " --spp 4 --noise 0 --seed 3 --dump-scene " + (dir / "b.json").string() + " -o " +
              (dir / "b.png").string())
              .status == 0);
  CHECK(read_text(dir / "a.json") == read_text(dir / "b.json"));
  int wa = 0, ha = 0, wb = 0, hb = 0;
  const auto a = read_srgb8((dir / "a.png").string(), &wa, &ha);
  const auto b = read_srgb8((dir / "b.png").string(), &wb, &hb);
  REQUIRE(a.has_value());
  REQUIRE(b.has_value());
  CHECK(wb == 64);
  CHECK(hb == 36);
  CHECK(*a == *b);
  const auto meta = read_metadata((dir / "b.png").string());
  REQUIRE(meta.has_value());
  CHECK(meta->at("walk:scene") == (dir / "a.json").string());
}

TEST_CASE(
    "walk-render still --scene with a corrupt file: exit status 2, one line, no file written") {
  const fs::path dir = fresh_folder("cli-corrupt");
  const fs::path scene = dir / "scene.json";
  std::string text = scene_to_json(corruptible(), 64, 36);
  const std::string find = "\"roughness\": 0.75}";
  const size_t at = text.find(find);
  REQUIRE(at != std::string::npos);
  text.replace(at, find.size(), "\"roughness\": -3}");
  std::ofstream(scene) << text;
  const fs::path out = dir / "out";
  fs::create_directories(out);
  const Outcome o = run("still --scene " + scene.string() + " -o " + (out / "x.png").string() +
                        " --dump-scene " + (out / "again.json").string());
  CHECK(o.status == 2);
  CHECK(o.err.rfind("walk-render: " + scene.string() + ":" + line_column(text, at + 13) + ": ",
                    0) == 0);
  CHECK(o.err.find("materials[2].roughness is -3, out of range; allowed [0, 1]") !=
        std::string::npos);
  CHECK(is_one_line(o.err));
  CHECK(fs::is_empty(out));

  const Outcome missing =
      run("still --scene " + (dir / "nothing.json").string() + " -o " + (out / "x.png").string());
  CHECK(missing.status == 2);
  CHECK(missing.err.find("nothing.json") != std::string::npos);
  CHECK(fs::is_empty(out));
}

TEST_CASE("scene JSON reader: footprints are capped (each ground hit tests every one)") {
  SceneDesc d = corruptible();
  d.ground.enabled = true;
  d.ground.footprints.assign(4097, Footprint{0.0f, 0.0f, 0.1f});
  const std::string message = error_of(scene_to_json(d, 64, 36));
  CHECK(message.find("ground.footprints has 4097 entries; allowed [0, 4096]") != std::string::npos);
  d.ground.footprints.resize(4096);
  CHECK(error_of(scene_to_json(d, 64, 36)).empty());
}

TEST_CASE("walk-render still --scene with a degenerate camera: exit 2, one line, no abort") {
  const fs::path dir = fresh_folder("cli-camera");
  const fs::path scene = dir / "scene.json";
  std::string text = scene_to_json(stick_still(), 32, 18);
  const size_t at = text.find("\"up\": [0, 1, 0]");
  REQUIRE(at != std::string::npos);
  text.replace(at, 15, "\"up\": [1e-30, 0, 0]");
  std::ofstream(scene) << text;
  const fs::path out = dir / "out";
  fs::create_directories(out);
  const Outcome o =
      run("still --scene " + scene.string() + " --spp 1 -o " + (out / "x.png").string());
  CHECK(o.status == 2);  // was 134: SIGABRT in Embree's ray validity assertion
  CHECK(o.err.find("camera.up = [1e-30, 0, 0]") != std::string::npos);
  CHECK(is_one_line(o.err));
  CHECK(fs::is_empty(out));
}

TEST_CASE("walk-render --scene refuses walk and look options and other drivers (exit 2)") {
  const fs::path dir = fresh_folder("cli-refuse");
  const fs::path scene = dir / "scene.json";
  std::ofstream(scene) << scene_to_json(stick_still(), 64, 36);
  const std::string out = " -o " + (dir / "x.png").string();
  for (const std::string& args : {"still --figure stick --scene " + scene.string() + out,
                                  "still --at step:0.2 --scene " + scene.string() + out,
                                  "still --sky uniform --scene " + scene.string() + out,
                                  "strip --scene " + scene.string() + out}) {
    INFO(args);
    const Outcome o = run(args);
    CHECK(o.status == 2);
    CHECK(o.err.find("--scene") != std::string::npos);
    CHECK(is_one_line(o.err));
  }
  CHECK_FALSE(fs::exists(dir / "x.png"));
}
