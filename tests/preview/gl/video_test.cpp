// walk-preview --video as a program: the film ffprobe finds in the file has exactly one
// frame per timeline frame (counted independently, as walk-solve's CSV rows), the walk's
// 1/dt frame rate, the size asked; bad input is one line and exit 2 before anything is
// drawn, and no run that fails or is interrupted leaves a file.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/shell_run.h"
#include "tests/support/tool_check.h"

namespace fs = std::filesystem;

namespace {

const std::string kProgram = std::string(WALK_BINARY_DIR) + "/walk-preview";

using Run = walk::testing::ShellRun;
using walk::testing::read_text;
using walk::testing::run_in;

// A fresh folder per test, so screenshots (out/) and outputs never mix.
fs::path scratch(const std::string& name) {
  return walk::testing::scratch_folder("walk-video-test", name);
}

// `command` under its own Xvfb server, as a shell command line.
std::string under_xvfb_command(const std::string& command) {
  const std::string server = std::to_string(5200 + getpid() % 4000);
  return "timeout 300 xvfb-run -a -n " + server + " -s '-screen 0 1280x1024x24 -noreset' " +
         command;
}

// A shell script run under its own Xvfb server.
Run under_xvfb(const fs::path& dir, const std::string& script_text) {
  std::ofstream(dir / "script.sh") << script_text;
  return run_in(dir, under_xvfb_command("sh ./script.sh"));
}

// The files a run left in `dir`, apart from the test's own.
std::vector<std::string> outputs(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name != "stdout.txt" && name != "stderr.txt" && name != "script.sh" && name != "probe.txt")
      names.push_back(name);
  }
  return names;
}

// The timeline's frame count, from walk-solve's CSV (one row a frame after the header):
// another program than the one under test.
int timeline_frames(const fs::path& dir, const std::string& walk) {
  const Run run = run_in(dir, std::string(WALK_SOLVE) + " " + walk + " -o frames.csv");
  REQUIRE(run.status == 0);
  std::ifstream in(dir / "frames.csv");
  int rows = 0;
  for (std::string line; std::getline(in, line);) rows += line.empty() ? 0 : 1;
  fs::remove(dir / "frames.csv");
  return rows - 1;
}

// ffprobe's view of the first video stream: "codec,width,height,pix_fmt,rate,frames".
std::string probe(const fs::path& dir, const std::string& file) {
  const Run run = run_in(dir,
                         "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
                         "stream=codec_name,width,height,pix_fmt,r_frame_rate,nb_read_frames "
                         "-of csv=p=0 '" +
                             file + "'");
  REQUIRE(run.status == 0);
  std::string line = run.out;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line;
}

// A long walk's film started under Xvfb (`env` before the program, such as TMPDIR=…) and
// interrupted once drawing has begun: when `ls -A folder | grep pattern` finds the
// temporary (it exists from the check on, with Ctrl-C already caught), and a second more.
// It must exit 130 and say so.
void check_interrupted_film(const fs::path& dir, const std::string& env, const std::string& video,
                            const std::string& folder, const std::string& pattern) {
  const Run run = under_xvfb(dir, env + kProgram + " --figure stick --steps 200 --video " + video +
                                      " --size 64x64 &\n"
                                      "pid=$!\n"
                                      "i=0; while [ -z \"$(ls -A " +
                                      folder + " | grep " + pattern +
                                      ")\" ] && [ $i -lt 600 ]; do "
                                      "sleep 0.1; i=$((i+1)); done\n"
                                      "sleep 1\n"
                                      "kill -INT $pid\n"
                                      "wait $pid; echo \"status $?\"\n");
  INFO(run.err);
  CHECK(run.out == "status 130\n");
  CHECK(run.err.find("interrupted; no video written") != std::string::npos);
}

// What every test here drives: the encoder, its probe, and a display to draw on.
bool have_tools() {
  return walk::testing::have_tools({"ffmpeg", "ffprobe", "xvfb-run"}, "ffmpeg, xvfb");
}

}  // namespace

TEST_CASE(
    "walk-preview --video writes an H.264 mp4 and a GIF with one frame per timeline frame at "
    "1/dt") {
  if (!have_tools()) return;
  const fs::path dir = scratch("films");
  const std::string walk = "--figure stick --steps 1";
  const int frames = timeline_frames(dir, walk);
  // A stick step: rest (1) + lift, step, pull-up (N = 25 each, the pull-up longer while the
  // trailing leg comes in) and the closing rest: more than 1 + 3·25.
  CHECK(frames > 76);
  // N = 10, dt = 0.05 s (the same 0.5 s a state): 20 frames a second, which a GIF holds
  // exactly (5 cs a frame); an odd size, which a GIF allows.
  const std::string gif_walk = walk + " --set N=10 --set dt=0.05";
  const int gif_frames = timeline_frames(dir, gif_walk);
  CHECK(gif_frames > 31);
  const Run run =
      under_xvfb(dir, kProgram + " " + walk + " --video walk.mp4 --size 320x240\n" + kProgram +
                          " " + gif_walk + " --video walk.gif --size 321x181\n");
  INFO(run.err);
  REQUIRE(run.status == 0);
  // dt = 0.02 s: 50 frames a second.
  CHECK(probe(dir, "walk.mp4") == "h264,320,240,yuv420p,50/1," + std::to_string(frames));
  CHECK(probe(dir, "walk.gif") == "gif,321,181,bgra,20/1," + std::to_string(gif_frames));
  // Only the two films: no temporaries left beside them.
  std::vector<std::string> left = outputs(dir);
  std::sort(left.begin(), left.end());
  CHECK(left == std::vector<std::string>{"walk.gif", "walk.mp4"});
  fs::remove_all(dir);
}

TEST_CASE("a GIF's memory does not grow with its frames: the palette is a pass of its own") {
  if (!have_tools()) return;
  const fs::path dir = scratch("gif-memory");
  // ffmpeg's own peak varies by about 35 MB from run to run whatever the film's length (88 to
  // 123 MB measured for the same 4-step GIF), so the films differ by enough frames (532) that
  // the bound below is three times that noise.
  const std::string one = "--figure stick --steps 1", many = "--figure stick --steps 8";
  const int extra = timeline_frames(dir, many) - timeline_frames(dir, one);
  REQUIRE(extra > 500);
  auto film = [&](const std::string& walk) {
    return walk::testing::max_rss_kb(
        dir, under_xvfb_command(kProgram + " " + walk + " --video walk.gif --size 480x270"));
  };
  const long short_film = film(one), long_film = film(many);
  INFO("max RSS " << short_film << " KB for 1 step, " << long_film << " KB for 8 steps");
  REQUIRE(short_film > 0);
  REQUIRE(long_film > 0);
  // One palette made on the way held every frame in ffmpeg: 4 steps took 282 MB more than
  // 1 at 640x360, over twice the extra frames' raw bytes. Two passes hold one frame. Half the
  // raw bytes (104 MB here) is a quarter of what that fault would add.
  const long extra_frames_kb = static_cast<long>(extra) * 480 * 270 * 3 / 1024;
  CHECK(long_film - short_film < extra_frames_kb / 2);
  // The film is whole: a GIF of every frame.
  CHECK(probe(dir, "walk.gif").find("gif,480,270,") == 0);
  fs::remove_all(dir);
}

TEST_CASE(
    "walk-preview --video refuses bad input in one line with exit 2 before anything is drawn") {
  const fs::path dir = scratch("refused");
  // No display is needed to be told: every check comes first.
  const auto refused = [&](const std::string& args, const std::string& env = "") {
    return run_in(dir, "env -u DISPLAY -u WAYLAND_DISPLAY timeout 60 env " + env + " " + kProgram +
                           " " + args);
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--video missing/walk.mp4", "the folder 'missing' does not exist"},
      {"--video walk.avi", "must name a .mp4 or .gif file"},
      {"--video walk.mp4 --size 641x360", "an H.264 --video needs even sides"},
      {"--video walk.mp4 --snapshot a.png", "--snapshot"},
      {"--video ''", "--video"},
  };
  for (const auto& [args, says] : cases) {
    const Run run = refused(args);
    INFO(args << " -> " << run.err);
    CHECK(run.status == 2);
    CHECK(run.err.find(says) != std::string::npos);
    CHECK(walk::testing::is_one_line(run.err));
    CHECK(outputs(dir).empty());
  }
  // Without ffmpeg on PATH: the package to install, and no temporary made.
  const Run no_ffmpeg = refused("--video walk.mp4", "PATH=/nonexistent");
  CHECK(no_ffmpeg.status == 2);
  CHECK(no_ffmpeg.err.find("Debian package: ffmpeg") != std::string::npos);
  CHECK(outputs(dir).empty());
  // A good target but no display: the temporary made for the check goes again.
  const Run no_display = refused("--video walk.mp4");
  CHECK(no_display.status == 2);
  CHECK(no_display.err.find("no display") != std::string::npos);
  CHECK(outputs(dir).empty());
  fs::remove_all(dir);
}

TEST_CASE("Ctrl-C during --video exits 130 and leaves neither the video nor its temporary") {
  if (!have_tools()) return;
  const fs::path dir = scratch("interrupted");
  check_interrupted_film(dir, "", "walk.mp4", ".", "'^\\.walk'");
  CHECK(outputs(dir).empty());
  fs::remove_all(dir);
}

TEST_CASE("Ctrl-C during a GIF's palette pass leaves no GIF, no temporary and no palette") {
  if (!have_tools()) return;
  const fs::path dir = scratch("interrupted-gif");
  fs::create_directories(dir / "tmp");
  check_interrupted_film(dir, "TMPDIR=\"$PWD/tmp\" ", "walk.gif", "tmp", "palette");
  std::vector<std::string> left = outputs(dir);
  CHECK(left == std::vector<std::string>{"tmp"});
  CHECK(fs::is_empty(dir / "tmp"));
  fs::remove_all(dir);
}
