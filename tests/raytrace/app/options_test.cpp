// walk-render's biased defaults, said and switchable: the radiance clamp (20) and glossy
// regularisation (α ≥ 0.3) are on unless --unbiased turns both off, and the switch changes
// the estimator where the clamp matters (a sky brighter than the clamp).
#include <catch2/catch.hpp>

#include <iostream>
#include <limits>
#include <sstream>

#include "raytrace/app/options.h"
#include "solver/base/input_error.h"
#include "tests/support/test_scenes.h"

using namespace walk::rt;
using namespace walk::rt::test;

namespace {

std::optional<RenderOptions> parse(std::vector<std::string> words) {
  words.insert(words.begin(), "walk-render");
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  return parse_options(static_cast<int>(argv.size()), argv.data());
}

// An albedo-0.5 sphere under a uniform sky of 100: every camera sample that sees the sky
// carries 100, above the clamp of 20.
SceneDesc bright_sky_scene() {
  SceneDesc desc;
  desc.poses = {sphere_and_capsule()};
  desc.materials = {diffuse(Color(0.5f))};
  desc.ground.enabled = false;
  desc.sky = uniform_sky(100.0f);
  desc.camera = looking_at({0.4f, 0.7f, 3.2f}, {0.4f, 0.6f, 0.0f});
  return desc;
}

}  // namespace

TEST_CASE("options: the clamp and the regularisation are on by default, --unbiased clears both") {
  const auto plain = parse({"still"});
  REQUIRE(plain.has_value());
  CHECK(plain->integrator.clamp == 20.0f);
  CHECK(plain->integrator.regularize_alpha == 0.3f);
  const auto unbiased = parse({"still", "--unbiased"});
  REQUIRE(unbiased.has_value());
  CHECK(unbiased->integrator.clamp == 0.0f);
  CHECK(unbiased->integrator.regularize_alpha == 0.0f);
  // Everything else stays as it was.
  CHECK(unbiased->integrator.max_depth == plain->integrator.max_depth);
  CHECK(unbiased->spp == plain->spp);
}

TEST_CASE("options: --unbiased with --clamp or --regularize is refused in one line") {
  for (const char* option : {"--clamp", "--regularize"}) {
    INFO(option);
    try {
      parse({"still", "--unbiased", option, "0.5"});
      FAIL("accepted");
    } catch (const walk::InputError& e) {
      const std::string what = e.what();
      CHECK(what.find("--unbiased") != std::string::npos);
      CHECK(what.find(option) != std::string::npos);
      CHECK(what.find('\n') == std::string::npos);
    }
  }
}

TEST_CASE("options: --help says the render is biased by default and how to turn it off") {
  std::ostringstream captured;
  std::streambuf* saved = std::cout.rdbuf(captured.rdbuf());
  const auto help = parse({"--help"});
  std::cout.rdbuf(saved);
  CHECK_FALSE(help.has_value());
  const std::string text = captured.str();
  CHECK(text.find("--unbiased") != std::string::npos);
  CHECK(text.find("--clamp 20") != std::string::npos);
  CHECK(text.find("--regularize 0.3") != std::string::npos);
}

TEST_CASE("options: --unbiased changes the estimator where the clamp matters, default clamps") {
  const EmbreeDevice device;
  const SceneDesc desc = bright_sky_scene();
  RenderSettings settings = tiny(16);
  settings.noise_target = 0.0f;
  settings.integrator = parse({"still"})->integrator;
  const RenderResult clamped = render_scene(device, desc, settings);
  settings.integrator = parse({"still", "--unbiased"})->integrator;
  const RenderResult unbiased = render_scene(device, desc, settings);
  // A pixel that sees only sky: 20 (the clamp) by default, the sky's true 100 unbiased.
  // The corner's camera samples all escape: the objects sit near the image's centre.
  const size_t corner = 0;
  CHECK(unbiased.image.depth[corner] == std::numeric_limits<float>::infinity());
  CHECK(clamped.image.color[corner].g == Approx(20.0f).epsilon(1e-5));
  CHECK(unbiased.image.color[corner].g == Approx(100.0f).epsilon(1e-5));
  CHECK(mean_luminance(unbiased.image) > 1.5 * mean_luminance(clamped.image));
}
