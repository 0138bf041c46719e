// walk-preview away from its defaults: every option `walk-preview --help` documents with a
// range or a set of words, a few of the walk's parameters from walk-solve's table, and a
// random list of the help's keys (typed values included), replayed before a snapshot. Each
// run either draws its picture (a PNG of the size asked, a status of finite numbers) or is
// refused in one line with no picture.
//
// WALK_RANDOM_PREVIEWS (default 16) sets the number of runs, all under one Xvfb server.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "preview/keys.h"
#include "solver/io/image_file.h"
#include "tests/support/documented_options.h"
#include "tests/support/shell_run.h"
#include "tests/support/tool_check.h"

namespace fs = std::filesystem;
using walk::testing::Documented;

namespace {

const std::string kProgram = std::string(WALK_BINARY_DIR) + "/walk-preview";

// Not drawn: what it writes or reads, and what would make a run long (drawn small below).
const std::set<std::string> kNotDrawn = {"--size", "--steps", "--frame", "--bench-fps"};

// Keys that leave the replay (quit), write beside it (s) or start a render (r).
const std::set<std::string> kNotPressed = {"q", "esc", "s", "r"};

std::vector<std::string> key_names() {
  std::vector<std::string> names;
  for (const preview::KeyBinding& binding : preview::key_bindings()) {
    for (const preview::Key& key : binding.keys) {
      for (std::string_view name : key.names) {
        if (name != "," && kNotPressed.count(std::string(name)) == 0) names.emplace_back(name);
      }
    }
  }
  // A typed value: digits, a point, a sign, an exponent, backspace.
  for (const char* typed : {"0", "1", "5", "9", "-", "e", "backspace"}) names.emplace_back(typed);
  return names;
}

}  // namespace

TEST_CASE("walk-preview over random options and keys: a picture or a refusal in one line") {
  if (!walk::testing::have_tools({"xvfb-run"}, "xvfb")) return;
  const std::vector<Documented> options =
      walk::testing::options_of(walk::testing::help_of(kProgram));
  const std::vector<Documented> params =
      walk::testing::params_of(walk::testing::help_of(WALK_SOLVE));
  walk::testing::check_documented(options,
                                  {"--figure", "--ik", "--fall", "--gait", "--view", "--samples"});
  REQUIRE(params.size() >= 30);
  const std::vector<std::string> keys = key_names();
  REQUIRE(keys.size() >= 40);

  const char* count_env = std::getenv("WALK_RANDOM_PREVIEWS");
  const int runs = count_env ? std::atoi(count_env) : 16;
  const fs::path dir = walk::testing::scratch_folder("walk-preview-random", "runs");
  std::mt19937 rng(20261221u);
  std::vector<std::string> commands;
  std::vector<std::pair<int, int>> sizes;
  std::ofstream script(dir / "script.sh");
  for (int run = 0; run < runs; ++run) {
    std::string args;
    for (const Documented& d : options) {
      if (kNotDrawn.count(d.name) == 0 && rng() % 3 != 0) {
        args += " " + d.name + " " + walk::testing::draw(d, rng);
      }
    }
    if (rng() % 3 == 0) args += " --plot";
    if (rng() % 4 == 0) args += " --onion " + std::string(rng() % 2 ? "states" : "3");
    for (int k = static_cast<int>(rng() % 4); k > 0; --k) {
      const Documented& p = params[rng() % params.size()];
      args += " --set " + p.name + "=" +
              (p.name == "N" ? std::to_string(4 + rng() % 40) : walk::testing::draw(p, rng));
    }
    std::string pressed;
    for (int k = static_cast<int>(rng() % 30); k > 0; --k) {
      pressed += (pressed.empty() ? "" : ",") + keys[rng() % keys.size()];
    }
    if (!pressed.empty()) args += " --keys " + pressed;
    const int width = 64 + static_cast<int>(rng() % 1000),
              height = 64 + static_cast<int>(rng() % 700);
    sizes.emplace_back(width, height);
    args += " --steps " + std::to_string(2 + rng() % 2) + " --size " + std::to_string(width) + "x" +
            std::to_string(height);
    commands.push_back(args);
    const std::string n = std::to_string(run);
    script << kProgram << args << " --print-status --snapshot shot" << n << ".png >out" << n
           << ".txt 2>err" << n << ".txt; echo $? >rc" << n << ".txt\n";
  }
  script.close();
  const std::string server = std::to_string(100 + (getpid() + 2500) % 5000);
  REQUIRE(walk::testing::run_in(dir, "timeout 600 xvfb-run -a -n " + server +
                                         " -s '-screen 0 1280x1024x24 -noreset' sh ./script.sh")
              .status == 0);

  int drawn = 0, refused = 0;
  std::map<std::string, int> reasons;
  for (int run = 0; run < runs; ++run) {
    const std::string n = std::to_string(run);
    const std::string err = walk::testing::read_text(dir / ("err" + n + ".txt"));
    const std::string out = walk::testing::read_text(dir / ("out" + n + ".txt"));
    const int status = std::stoi(walk::testing::read_text(dir / ("rc" + n + ".txt")));
    INFO("walk-preview" << commands[static_cast<size_t>(run)] << "\n" << err);
    const fs::path shot = dir / ("shot" + n + ".png");
    if (status == 2) {
      ++refused;
      ++reasons[err.substr(0, std::min(err.find_first_of(":=(", 14), err.find('\n')))];
      CHECK(walk::testing::is_one_line(err));
      CHECK(err.rfind("walk-preview: ", 0) == 0);
      CHECK_FALSE(fs::exists(shot));
      continue;
    }
    REQUIRE(status == 0);
    ++drawn;
    std::ifstream in(shot, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::optional<walk::PngImage> png = walk::decode_png(bytes);
    REQUIRE(png.has_value());
    CHECK(png->width == sizes[static_cast<size_t>(run)].first);
    CHECK(png->height == sizes[static_cast<size_t>(run)].second);
    // One status line; every number in it finite, the frame inside the walk.
    CHECK(walk::testing::is_one_line(out));
    CHECK(out.find("nan") == std::string::npos);
    CHECK(out.find("inf") == std::string::npos);
    const size_t frame = out.find("\"frame\": "), frames = out.find("\"frames\": ");
    REQUIRE(frame != std::string::npos);
    REQUIRE(frames != std::string::npos);
    CHECK(std::stol(out.substr(frame + 9)) < std::stol(out.substr(frames + 10)));
  }
  std::cout << "walk-preview over random options and keys: " << drawn << " pictures, " << refused
            << " refused in one line\n";
  for (const auto& [reason, count] : reasons) std::cout << "  " << count << "  " << reason << "\n";
  CHECK(drawn >= runs / 4);
  fs::remove_all(dir.parent_path());
}
