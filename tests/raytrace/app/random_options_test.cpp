// walk-render away from its defaults: every option `walk-render --help` documents with a
// range or a set of values, and a few of the walk's parameters from `walk-solve --help`'s
// table, drawn across the whole of what the help allows, for every driver, figure, gait,
// fall and IK mode. Each run either writes whole images (no NaN in any EXR layer, no
// infinity but the depth of sky pixels) or is refused in one line with nothing written.
// The ranges come from the help text, so a new option is drawn as soon as it is documented.
//
// WALK_RANDOM_RENDERS (default 24) sets the number of runs. A failure prints the command.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/documented_options.h"
#include "tests/support/shell_run.h"
#include "tests/support/tool_check.h"

namespace fs = std::filesystem;
using walk::testing::Documented;
using walk::testing::split;

namespace {

const std::string kRender = std::string(WALK_BINARY_DIR) + "/walk-render";

// Options the run does not draw: where it writes, what it reads, how it is split or
// timed, and the sizes and counts that would make a run take minutes (drawn small below).
const std::set<std::string> kNotDrawn = {
    "--format", "--threads", "--size", "--spp",   "--min-spp",         "--steps",
    "--frame",  "--fps",     "--time", "--poses", "--turntable-frames"};

// Non-finite values in an EXR, as oiiotool counts them: NaN in any channel, infinity in
// any but Z (the sky's depth is +inf by design, docs/render.md).
std::string non_finite(const fs::path& dir, const fs::path& exr) {
  const std::string stats =
      walk::testing::run_in(dir, "oiiotool --stats '" + exr.string() + "'").out;
  std::string info = walk::testing::run_in(dir, "oiiotool --info -v '" + exr.string() + "'").out;
  const size_t list = info.find("channel list: ");
  REQUIRE(list != std::string::npos);
  info = info.substr(list + 14, info.find('\n', list) - list - 14);
  std::vector<std::string> channels;
  for (std::string c : split(info, ',')) {
    c.erase(0, c.find_first_not_of(' '));
    channels.push_back(c);
  }
  std::string said;
  for (const char* what : {"NanCount", "InfCount"}) {
    const size_t at = stats.find(std::string("Stats ") + what + ":");
    REQUIRE(at != std::string::npos);
    std::stringstream counts(stats.substr(at + std::string(what).size() + 7));
    for (size_t c = 0; c < channels.size(); ++c) {
      long n = 0;
      counts >> n;
      if (n > 0 && !(std::string(what) == "InfCount" && channels[c] == "Z")) {
        said += " " + std::to_string(n) + " " + what + " in " + channels[c];
      }
    }
  }
  return said;
}

std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files.push_back(e.path());
  }
  return files;
}

}  // namespace

TEST_CASE("walk-render over random options: whole images or a refusal in one line") {
  if (!walk::testing::have_tools({"oiiotool"}, "openimageio-tools")) return;
  {
    // The check itself sees what it looks for: NaN and infinity in colour, not in depth.
    const fs::path dir = walk::testing::scratch_folder("walk-render-random", "check");
    REQUIRE(walk::testing::run_in(dir,
                                  "oiiotool --pattern constant:color=nan,inf,0,inf 4x4 4 "
                                  "--chnames R,G,B,Z -d float -o bad.exr")
                .status == 0);
    CHECK(non_finite(dir, dir / "bad.exr") == " 16 NanCount in R 16 InfCount in G");
  }
  const std::vector<Documented> options =
      walk::testing::options_of(walk::testing::help_of(kRender));
  const std::vector<Documented> params =
      walk::testing::params_of(walk::testing::help_of(WALK_SOLVE));
  // The help documents what it should: the look, the sampler, the camera, the walk.
  walk::testing::check_documented(
      options, {"--figure", "--ik", "--fall", "--gait", "--noise", "--max-depth", "--clamp",
                "--sky", "--sun-elevation", "--aperture", "--shutter"});
  REQUIRE(options.size() >= 30);
  REQUIRE(params.size() >= 30);

  const char* count_env = std::getenv("WALK_RANDOM_RENDERS");
  const int runs = count_env ? std::atoi(count_env) : 24;
  const std::vector<std::string> drivers = {"still", "still", "turntable", "sequence", "strip"};
  const std::vector<std::string> flags = {"--area-light", "--footprints", "--unbiased"};
  std::mt19937 rng(20261221u);
  int written = 0, refused = 0;
  std::map<std::string, int> reasons;
  for (int run = 0; run < runs; ++run) {
    const fs::path dir =
        walk::testing::scratch_folder("walk-render-random", "run" + std::to_string(run));
    const std::string driver = drivers[run % drivers.size()];
    std::string args = driver;
    std::set<std::string> chosen;
    for (const std::string& flag : flags) {
      if (rng() % 3 == 0) chosen.insert(flag);
    }
    for (const Documented& d : options) {
      // --unbiased is --clamp 0 --regularize 0, and refuses either given beside it.
      const bool set_by_unbiased = d.name == "--clamp" || d.name == "--regularize";
      if (kNotDrawn.count(d.name) || (set_by_unbiased && chosen.count("--unbiased"))) continue;
      if (rng() % 4 != 0) args += " " + d.name + " " + walk::testing::draw(d, rng);
    }
    for (const std::string& flag : chosen) args += " " + flag;
    // Up to three of the walk's parameters, N kept small (each state N frames).
    for (int k = static_cast<int>(rng() % 4); k > 0; --k) {
      const Documented& p = params[rng() % params.size()];
      args += " --set " + p.name + "=" +
              (p.name == "N" ? std::to_string(4 + rng() % 40) : walk::testing::draw(p, rng));
    }
    args += " --steps " + std::to_string(2 + rng() % 2) + " --spp " +
            std::to_string(1 + rng() % 2) + " --min-spp 1 --threads " +
            std::to_string(1 + rng() % 2);
    const bool exr = rng() % 2 == 0;
    if (driver == "still") {
      args += " --size " + std::to_string(1 + rng() % 48) + "x" + std::to_string(1 + rng() % 27) +
              " -o out/a." + (exr ? "exr" : "png");
    } else if (driver == "strip") {
      args += " --size 240x120 --poses " + std::to_string(2 + rng() % 5) + " -o out/a." +
              (exr ? "exr" : "png");
    } else {
      args += std::string(" --size 24x14 --frames 0-1 --turntable-frames 2 --format ") +
              (exr ? "exr" : "png") + " -o out/frames";
    }
    fs::create_directories(dir / "out");
    const walk::testing::ShellRun r =
        walk::testing::run_in(dir, "timeout 300 " + kRender + " " + args + " -q");
    INFO("walk-render " << args << "\n" << r.err);
    const std::vector<fs::path> files = files_under(dir / "out");
    if (r.status == 2) {
      ++refused;
      ++reasons[r.err.substr(0, std::min(r.err.find_first_of(":=(", 13), r.err.find('\n')))];
      CHECK(walk::testing::is_one_line(r.err));
      CHECK(r.err.rfind("walk-render: ", 0) == 0);
      CHECK(files.empty());
      continue;
    }
    REQUIRE(r.status == 0);
    ++written;
    CHECK_FALSE(files.empty());
    for (const fs::path& file : files) {
      INFO(file.filename().string());
      CHECK(file.filename().string().find(".tmp") == std::string::npos);
      if (file.extension() == ".exr") CHECK(non_finite(dir, file).empty());
    }
    fs::remove_all(dir);
  }
  std::cout << "walk-render over random options: " << written << " runs wrote their images, "
            << refused << " were refused in one line\n";
  for (const auto& [reason, count] : reasons) std::cout << "  " << count << "  " << reason << "\n";
  // Enough runs get through for the images' checks to mean something.
  CHECK(written >= runs / 4);
}
