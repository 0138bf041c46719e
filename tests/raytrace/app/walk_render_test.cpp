// walk-render as a user runs it: sharded renders equal unsharded ones, --resume skips
// finished frames, Ctrl-C leaves a partial image marked as such, files carry their
// metadata, and bad input is one line on stderr, exit status 2, and no file written.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "raytrace/app/image_io.h"
#include "raytrace/app/options.h"
#include "solver/base/input_error.h"
#include "solver/cli/option_checks.h"
#include "solver/model/state_machine.h"
#include "tests/support/shell_run.h"
#include "tests/support/signal_wait.h"

namespace fs = std::filesystem;
using walk::rt::read_metadata;
using walk::rt::read_srgb8;

namespace {

const std::string kRender = std::string(WALK_BINARY_DIR) + "/walk-render";

using Outcome = walk::testing::ShellRun;
using walk::testing::is_one_line;

// Runs walk-render with `args` (a shell word list), capturing its output; `env` prefixes it.
Outcome run(const std::string& args, const std::string& env = "") {
  return walk::testing::run_command(env + kRender + " " + args + " -q");
}

fs::path fresh_folder(const std::string& name) {
  return walk::testing::scratch_folder("walk-render-test", name);
}

std::vector<uint8_t> pixels(const fs::path& file) {
  int w = 0, h = 0;
  const auto rgb = read_srgb8(file.string(), &w, &h);
  REQUIRE(rgb.has_value());
  return *rgb;
}

size_t files_in(const fs::path& folder) {
  size_t n = 0;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) n += entry.is_regular_file();
  return n;
}

const char* kTiny = " --size 32x18 --spp 2 --noise 0 --steps 1";

}  // namespace

TEST_CASE("a sharded sequence equals the unsharded one, frame for frame") {
  const fs::path whole = fresh_folder("whole"), shards = fresh_folder("shards");
  REQUIRE(run("sequence --frames 2-6 -o " + whole.string() + kTiny).status == 0);
  for (const char* shard : {"0/3", "1/3", "2/3"}) {
    REQUIRE(run(std::string("sequence --frames 2-6 --shard ") + shard + " -o " + shards.string() +
                kTiny)
                .status == 0);
  }
  REQUIRE(files_in(whole) == 5);
  REQUIRE(files_in(shards) == 5);
  for (int f = 2; f <= 6; ++f) {
    const std::string name = "frame_000" + std::to_string(f) + ".png";
    INFO(name);
    CHECK(pixels(whole / name) == pixels(shards / name));
  }
  // A different seed changes the pixels: the comparison above can fail.
  const fs::path other = fresh_folder("other");
  REQUIRE(run("sequence --frames 2-2 --seed 9 -o " + other.string() + kTiny).status == 0);
  CHECK(pixels(other / "frame_0002.png") != pixels(whole / "frame_0002.png"));
}

TEST_CASE("resuming re-renders only frames that are missing") {
  const fs::path folder = fresh_folder("resume");
  REQUIRE(run("turntable --turntable-frames 3 -o " + folder.string() + kTiny).status == 0);
  const auto before = fs::last_write_time(folder / "frame_0001.png");
  fs::remove(folder / "frame_0002.png");
  REQUIRE(run("turntable --turntable-frames 3 --resume -o " + folder.string() + kTiny).status == 0);
  CHECK(fs::last_write_time(folder / "frame_0001.png") == before);
  CHECK(fs::exists(folder / "frame_0002.png"));
}

TEST_CASE("resuming re-renders a frame cut short (truncated PNG and EXR)") {
  for (const std::string format : {"png", "exr"}) {
    INFO(format);
    const fs::path folder = fresh_folder("resume-truncated-" + format);
    const std::string args =
        "turntable --turntable-frames 3 --format " + format + " -o " + folder.string() + kTiny;
    REQUIRE(run(args).status == 0);
    const fs::path cut = folder / ("frame_0001." + format);
    fs::resize_file(cut, fs::file_size(cut) / 2);  // header and metadata survive
    REQUIRE(read_metadata(cut.string()).has_value());
    REQUIRE_FALSE(walk::rt::reads_whole(cut.string()));
    const auto kept = fs::last_write_time(folder / ("frame_0000." + format));
    const Outcome resumed = run(args + " --resume");
    REQUIRE(resumed.status == 0);
    CHECK(resumed.err.empty());  // libpng's own "libpng error: …" stays unsaid
    CHECK(walk::rt::reads_whole(cut.string()));
    CHECK(fs::last_write_time(folder / ("frame_0000." + format)) == kept);
  }
}

TEST_CASE("images carry their parameters, EXR has albedo, normal and depth layers") {
  const fs::path folder = fresh_folder("meta");
  REQUIRE(run("still --seed 5 --format both -o " + (folder / "s.png").string() + kTiny).status ==
          0);
  for (const char* name : {"s.png", "s.exr"}) {
    const auto m = read_metadata((folder / name).string());
    REQUIRE(m.has_value());
    CHECK(m->at("walk:seed") == "5");
    CHECK(m->at("walk:spp") == "2");
    CHECK(m->at("walk:partial") == "0");
    CHECK(m->at("walk:params").find("L=") != std::string::npos);
  }
  const walk::testing::ShellRun listing =
      walk::testing::run_command("oiiotool --info -v " + (folder / "s.exr").string());
  REQUIRE(listing.status == 0);
  CHECK(listing.out.find("albedo.R") != std::string::npos);
  CHECK(listing.out.find("normal.Z") != std::string::npos);
  CHECK(listing.out.find("10 channel") != std::string::npos);
}

TEST_CASE("Ctrl-C writes the image so far, marked partial, and exits 130") {
  const fs::path folder = fresh_folder("interrupt");
  const std::string out = (folder / "still.png").string();
  CHECK(walk::test::interrupted_long_still(kRender, out) == 130);
  const auto m = read_metadata(out);
  REQUIRE(m.has_value());
  CHECK(m->at("walk:partial") == "1");
}

TEST_CASE("walk-render clamps --threads above the cores: one line, none under -q, no TBB warning") {
  const fs::path folder = fresh_folder("threads");
  const int cores = walk::rt::cores_here();
  const std::string args = kRender + " still --threads " + std::to_string(cores + 1) +
                           " --size 32x18 --spp 1 --noise 0 -o " + (folder / "s.png").string();
  const Outcome loud = walk::testing::run_command(args);
  REQUIRE(loud.status == 0);
  const std::string line = "walk-render: --threads " + std::to_string(cores + 1) +
                           " is more than the " + std::to_string(cores) + " core" +
                           (cores == 1 ? "" : "s") + " here; using " + std::to_string(cores) + "\n";
  CHECK(loud.err.substr(0, line.size()) == line);
  CHECK(loud.err.find("--threads", line.size()) == std::string::npos);  // said once
  CHECK(loud.err.find("TBB") == std::string::npos);
  const Outcome quiet = run(args.substr(kRender.size() + 1));
  REQUIRE(quiet.status == 0);
  CHECK(quiet.err.empty());
  CHECK(fs::exists(folder / "s.png"));
  // At the cores, nothing is said.
  const Outcome exact = walk::testing::run_command(
      kRender + " still --threads " + std::to_string(cores) +
      " --size 32x18 --spp 1 --noise 0 -o " + (folder / "t.png").string());
  REQUIRE(exact.status == 0);
  CHECK(exact.err.find("--threads") == std::string::npos);
}

TEST_CASE("bad input: one line naming it, exit status 2, nothing written") {
  const fs::path folder = fresh_folder("bad");
  const fs::path corrupt = folder.parent_path() / "corrupt.toml";
  std::ofstream(corrupt) << "[walk\nfigure = = 'monster'\n";
  const std::string out = " -o " + (folder / "x.png").string();
  const std::string dir = " -o " + (folder / "seq").string();
  struct Case {
    std::string args, mentions;
  };
  const std::vector<Case> cases = {
      {"dance" + out, "dance"},
      {"still --bogus" + out, "--bogus"},
      {"still --size 0x10" + out, "--size"},
      {"still --size 20000x10" + out, "16384"},
      {"still --size wide" + out, "--size"},
      {"still --spp 0" + out, "--spp"},
      {"still --spp many" + out, "--spp"},
      {"still --frame 100000" + out, "--frame"},
      {"still --at walk:0.5" + out, "walk"},
      {"still --at step:1.5" + out, "[0, 1]"},
      {"sequence --shard 3/3" + dir, "--shard"},
      {"sequence --frames 5-1" + dir, "--frames"},
      {"sequence --frames 0-100000" + dir, "--frames"},
      {"still --sky purple" + out, "--sky"},
      {"still --sampler halton" + out, "allowed: sobol, independent"},
      {"still --regularize 1.5" + out, "[0, 1]"},
      {"still -o " + (folder / "x.jpg").string(), ".jpg"},
      {"still -o /proc/walk-render-cannot/x.png", "/proc/walk-render-cannot"},
      {"still --lesson " + corrupt.string() + out, "corrupt.toml"},
      {"still --set L=-1" + out, "L"},
      {"turntable --video out.avi" + dir, "--video"},
  };
  for (const Case& c : cases) {
    INFO("walk-render " << c.args);
    const Outcome o = run(c.args);
    CHECK(o.status == 2);
    CHECK(o.err.find(c.mentions) != std::string::npos);
    CHECK(is_one_line(o.err));
    CHECK(o.err.rfind("walk-render: ", 0) == 0);
  }
  // ffmpeg missing: said before anything is rendered.
  const Outcome no_ffmpeg =
      run("turntable --video " + (folder / "t.mp4").string() + dir, "PATH=/nonexistent ");
  CHECK(no_ffmpeg.status == 2);
  CHECK(no_ffmpeg.err.find("ffmpeg") != std::string::npos);
  CHECK(files_in(folder) == 0);
}

namespace {
// walk-render --help, the line of `option` and its wrapped continuation.
std::string help_of(const std::string& option) {
  const walk::testing::ShellRun shown = walk::testing::run_command(kRender + " --help");
  REQUIRE(shown.status == 0);
  const std::string help = shown.out;
  const size_t at = help.find("  " + option + " ");
  REQUIRE(at != std::string::npos);
  return help.substr(at, help.find("\n  -", at + 1) - at);
}

// A float as CLI11 shows a default (through a stream).
std::string shown(float value) {
  std::ostringstream s;
  s << value;
  return s.str();
}
}  // namespace

// Whether --help shows `value` as `option`'s default (CLI11: "--spp INT:[1, 1048576]=64").
bool shows_default(const std::string& option, const std::string& value) {
  const std::string line = help_of(option);
  const size_t at = line.find("=" + value);
  const size_t after = at + 1 + value.size();
  return at != std::string::npos && after < line.size() &&
         (line[after] == ' ' || line[after] == '\n');
}

TEST_CASE("walk-render --help shows the defaults the options really start from") {
  const walk::rt::RenderOptions defaults;
  CHECK(shows_default("--checker", shown(defaults.look.checker_size)));
  CHECK(shows_default("--sky-intensity", shown(defaults.look.sky_intensity)));
  CHECK(shows_default("--clamp", shown(defaults.integrator.clamp)));
  CHECK(shows_default("--regularize", shown(defaults.integrator.regularize_alpha)));
  CHECK(shows_default("--spp", std::to_string(defaults.spp)));
  CHECK(shows_default("--size",
                      std::to_string(defaults.width) + "x" + std::to_string(defaults.height)));
  CHECK(shows_default("--sky", walk::rt::sky_name(defaults.look.sky)));
  // No hand-written "(default ...)" left to disagree with the code.
  CHECK(help_of("--checker").find("(default") == std::string::npos);
  CHECK(help_of("--sky-intensity").find("(default") == std::string::npos);
}

TEST_CASE("walk-render checks --size, --frame and --at with the shared options' code") {
  const fs::path folder = fresh_folder("shared");
  const std::string out = " -o " + (folder / "x.png").string();
  for (const std::string size : {"wide", "0x10", "20000x10", "12x", "x12", "1.5x2"}) {
    INFO(size);
    std::string expected;
    try {
      walk::parse_image_size("--size", size, {1, walk::rt::kMaxImageSide});
    } catch (const walk::InputError& e) {
      expected = e.what();
    }
    REQUIRE_FALSE(expected.empty());
    const Outcome o = run("still --size " + size + out);
    CHECK(o.status == 2);
    CHECK(o.err == "walk-render: " + expected + "\n");
  }
  const Outcome both = run("still --frame 1 --at step:0.5" + out);
  CHECK(both.status == 2);
  CHECK(both.err.find("excludes") != std::string::npos);
  const Outcome state = run("still --at walk:0.5" + out);
  CHECK(state.err.rfind("walk-render: --at 'walk:0.5': unknown state 'walk'", 0) == 0);
  const Outcome negative = run("still --frame -1" + out);
  CHECK(negative.status == 2);
  CHECK(negative.err.find("--frame = -1 is out of range") != std::string::npos);
  CHECK(files_in(folder) == 0);
}

TEST_CASE("a still without --frame or --at is mid-stride in either gait") {
  // With --gait natural it asked for step:0.5, a state only the seed's gait has, and every
  // such still was refused: "the walk has no state 'step' in step 0; allowed steps [0, 1]".
  const fs::path folder = fresh_folder("mid-stride");
  for (const walk::Gait gait : {walk::Gait::Seed, walk::Gait::Natural}) {
    const std::string name = walk::gait_name(gait);
    INFO(name);
    const std::string out = (folder / (name + ".png")).string();
    const Outcome o = run("still --figure stick --steps 3 --gait " + name +
                          " --size 32x18 --spp 1 --noise 0 -o " + out);
    INFO(o.err);
    REQUIRE(o.status == 0);
    walk::WalkSpec spec;
    spec.figure = walk::FigureKind::Stick;
    spec.params = walk::default_params(spec.figure);
    spec.steps = 3;
    spec.gait = gait;
    const walk::Timeline walk = walk::solve_walk(spec);
    const walk::StateAt at = walk::mid_stride(gait);
    const auto m = read_metadata(out);
    REQUIRE(m.has_value());
    CHECK(m->at("walk:frame") == std::to_string(walk.at_state(at.state, at.fraction).index));
  }
}

TEST_CASE("an out-of-range value names the option, the value and the range with its unit") {
  const fs::path folder = fresh_folder("ranges");
  const std::string out = " -o " + (folder / "x.png").string();
  const Outcome o = run("still --sun-radius 30" + out);
  CHECK(o.status == 2);
  CHECK(o.err == "walk-render: --sun-radius = 30 is out of range; allowed [0.05, 20] deg\n");
  const Outcome time = run("still --time 0.001" + out);
  CHECK(time.err.find("--time = 0.001 is out of range; allowed 0 or [0.01, ") != std::string::npos);
  const Outcome sky = run("still --sky daylite" + out);
  CHECK(sky.err.find("did you mean 'daylight'?") != std::string::npos);
  CHECK(files_in(folder) == 0);
}
