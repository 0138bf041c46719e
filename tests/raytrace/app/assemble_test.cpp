// The farm's last step and its retries (issue 28): `assemble` names every frame of a
// sequence's folder that is missing, partial, foreign or cut short and writes no video, or
// writes it at the walk's exact frame rate; `--resume --video` over a complete folder
// makes the video; `--shard auto/N` takes its index from Slurm; and two runs over the
// same frame at once both succeed and leave one whole frame.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "raytrace/app/drivers.h"
#include "raytrace/app/image_io.h"
#include "raytrace/app/video.h"
#include "tests/support/shell_run.h"
#include "tests/support/tool_check.h"

namespace fs = std::filesystem;
using namespace walk::rt;

namespace {

const std::string kRender = std::string(WALK_BINARY_DIR) + "/walk-render";
// Eight frames of the stick person's walk, small and fast.
const std::string kWalk = " --figure stick --steps 1 --size 32x18 --spp 1 --noise 0 --frames 0-7";

using Outcome = walk::testing::ShellRun;

Outcome run(const std::string& args, const std::string& env = "") {
  return walk::testing::run_command(env + kRender + " " + args + " -q");
}

fs::path fresh_folder(const std::string& name) {
  return walk::testing::scratch_folder("walk-render-assemble", name);
}

fs::path frame(const fs::path& folder, int number) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", number);
  return folder / name;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// ffprobe's "rate,frames" of the video's first stream, counted by decoding it.
std::string probe(const fs::path& video) {
  const Outcome r = walk::testing::run_command(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=r_frame_rate,nb_read_frames -of csv=p=0 '" +
      video.string() + "'");
  REQUIRE(r.status == 0);
  std::string line = r.out;
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line;
}

size_t temporaries_in(const fs::path& folder) {
  size_t n = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    n += entry.path().filename().string().find(".tmp-") != std::string::npos;
  }
  return n;
}

}  // namespace

TEST_CASE("a walk's frame rate is 1/dt exactly, in lowest terms") {
  CHECK(frame_rate_of_step(0.02) == FrameRate{50, 1});
  CHECK(frame_rate_of_step(0.01) == FrameRate{100, 1});
  CHECK(frame_rate_of_step(0.0083) == FrameRate{10000, 83});  // 120.48 fps, not 120
  CHECK(frame_rate_of_step(0.03) == FrameRate{100, 3});
  CHECK(frame_rate_of_step(0.0025) == FrameRate{400, 1});
  CHECK(frame_rate_of_step(1.0) == FrameRate{1, 1});
  CHECK(frame_rate_of_step(0.0083).text() == "10000/83");
  // Terms past ffmpeg's bound: the nearest fraction within it, still 1/dt to 1e-12.
  const FrameRate far = frame_rate_of_step(0.1234567);
  CHECK(far.num <= kMaxFrameRateTerm);
  CHECK(far.den <= kMaxFrameRateTerm);
  CHECK(double(far.num) / double(far.den) == Approx(1.0 / 0.1234567).epsilon(1e-12));
  CHECK_FALSE(far == FrameRate{10000000, 1234567});
  CHECK(frame_rate_of_step(1e-7) == FrameRate{kMaxFrameRateTerm, 1});
}

TEST_CASE("every driver the command line names has its row, in the names' order") {
  const std::span<const DriverInfo> rows = driver_infos();
  REQUIRE(rows.size() == kDriverNames.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    CHECK(rows[i].driver == kDriverNames[i].value);
    CHECK(&driver_info(rows[i].driver) == &rows[i]);
  }
  // assemble checks the sequence's own frames and renders none; a turntable runs at 24.
  CHECK(driver_info(Driver::Assemble).jobs == driver_info(Driver::Sequence).jobs);
  CHECK_FALSE(driver_info(Driver::Assemble).renders);
  CHECK(driver_info(Driver::Turntable).fps == 24);
}

TEST_CASE("assemble names every frame that is not the sequence's and writes no video") {
  if (!walk::testing::have_tools({"ffmpeg", "ffprobe"}, "ffmpeg")) return;
  const fs::path folder = fresh_folder("frames");
  const fs::path video = folder.parent_path() / "frames.mp4";
  fs::remove(video);
  const std::string args = kWalk + " -o " + folder.string();
  REQUIRE(run("sequence" + args).status == 0);
  // What a farm run leaves when it goes wrong, one frame each:
  fs::remove(frame(folder, 2));  // a task died before it
  REQUIRE(run("sequence --frames 3-3 --seed 9" + kWalk.substr(0, kWalk.find(" --frames")) + " -o " +
              folder.string())
              .status == 0);                                               // other settings made it
  fs::resize_file(frame(folder, 4), fs::file_size(frame(folder, 4)) / 2);  // a killed copy
  Image half(32, 18);
  write_image(frame(folder, 5).string(), half, ToneSettings{},
              {{"walk:partial", "1"}, {"walk:fingerprint", "0"}});                // Ctrl-C
  write_srgb8(frame(folder, 6).string(), 2, 2, std::vector<uint8_t>(12, 7), {});  // a stranger's

  const Outcome refused = run("assemble " + folder.string() + kWalk);
  CHECK(refused.status == 2);
  const std::vector<std::string> said = lines_of(refused.err);
  REQUIRE(said.size() == 6);  // one line a frame, then what it comes to
  const std::vector<std::pair<int, std::string>> expected = {{2, ": missing"},
                                                             {3, ": foreign"},
                                                             {4, ": cut short"},
                                                             {5, ": partial"},
                                                             {6, ": not a frame"}};
  for (size_t i = 0; i < expected.size(); ++i) {
    INFO(said[i]);
    CHECK(said[i].find(frame(folder, expected[i].first).string() + expected[i].second) !=
          std::string::npos);
  }
  CHECK(said.back().find("5 of 8 frame files are not ready") != std::string::npos);
  CHECK(said.back().find("no video written") != std::string::npos);
  CHECK_FALSE(fs::exists(video));
  CHECK(temporaries_in(folder.parent_path()) == 0);

  // --resume renders exactly those five again; then the folder assembles.
  const auto kept = fs::last_write_time(frame(folder, 0));
  REQUIRE(run("sequence --resume" + args).status == 0);
  CHECK(fs::last_write_time(frame(folder, 0)) == kept);
  const Outcome made = run("assemble " + folder.string() + kWalk);
  CHECK(made.status == 0);
  CHECK(made.err.empty());
  REQUIRE(fs::exists(video));
  CHECK(probe(video) == "50/1,8");
}

TEST_CASE("assemble writes the video at a walk's own rate, 1/dt as a fraction") {
  if (!walk::testing::have_tools({"ffmpeg", "ffprobe"}, "ffmpeg")) return;
  const fs::path folder = fresh_folder("rate");
  // dt = 0.0083 s with N = 60 keeps the fall's 0.5 s: 120.48... frames a second.
  const std::string walk =
      " --figure monster2 --steps 1 --set dt=0.0083 --set N=60 --size 32x18 --spp 1 --noise 0 "
      "--frames 0-5 -o " +
      folder.string();
  REQUIRE(run("sequence" + walk).status == 0);
  REQUIRE(run("assemble" + walk + " --video " + (folder / "walk.mp4").string()).status == 0);
  CHECK(probe(folder / "walk.mp4") == "10000/83,6");
}

TEST_CASE("the video writer refuses a video ffmpeg cut short at a missing frame") {
  if (!walk::testing::have_tools({"ffmpeg", "ffprobe"}, "ffmpeg")) return;
  const fs::path folder = fresh_folder("gap");
  for (int f : {0, 1, 3}) write_image(frame(folder, f).string(), Image(32, 18), {}, {});
  const fs::path video = folder / "walk.mp4";
  // ffmpeg stops at frame 2 and exits 0: two frames, where four were asked for.
  CHECK_THROWS_WITH(make_video((folder / "frame_%04d.png").string(), 0, 4, {50, 1}, video.string()),
                    Catch::Contains("ffmpeg wrote 2 frames of 4"));
  CHECK_FALSE(fs::exists(video));
  CHECK(temporaries_in(folder) == 0);
  make_video((folder / "frame_%04d.png").string(), 0, 2, {50, 1}, video.string());
  CHECK(probe(video) == "50/1,2");
}

TEST_CASE("sequence --resume --video over a folder whose frames are all complete makes the video") {
  if (!walk::testing::have_tools({"ffmpeg", "ffprobe"}, "ffmpeg")) return;
  const fs::path folder = fresh_folder("resume-video");
  const std::string args = kWalk + " -o " + folder.string();
  REQUIRE(run("sequence" + args).status == 0);
  const fs::path video = folder / "walk.mp4";
  const auto kept = fs::last_write_time(frame(folder, 7));
  REQUIRE(run("sequence --resume" + args + " --video " + video.string()).status == 0);
  CHECK(fs::last_write_time(frame(folder, 7)) == kept);  // nothing rendered again
  REQUIRE(fs::exists(video));
  CHECK(probe(video) == "50/1,8");
}

TEST_CASE(
    "sequence --shard auto/N takes the index from SLURM_ARRAY_TASK_ID, the count stays given") {
  const fs::path folder = fresh_folder("auto");
  REQUIRE(
      run("sequence --shard auto/4" + kWalk + " -o " + folder.string(), "SLURM_ARRAY_TASK_ID=1 ")
          .status == 0);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  CHECK(names == std::vector<std::string>{"frame_0001.png", "frame_0005.png"});
  const Outcome unset = run("sequence --shard auto/4" + kWalk + " -o " + folder.string(),
                            "env -u SLURM_ARRAY_TASK_ID ");
  CHECK(unset.status == 2);
  CHECK(walk::testing::is_one_line(unset.err));
  CHECK(unset.err.find("SLURM_ARRAY_TASK_ID is not set") != std::string::npos);
  const Outcome beyond =
      run("sequence --shard auto/4" + kWalk + " -o " + folder.string(), "SLURM_ARRAY_TASK_ID=4 ");
  CHECK(beyond.status == 2);
  CHECK(beyond.err.find("--shard auto/4 (4) is out of range") != std::string::npos);
  // assemble reads every frame: a shard of it, or a folder given to another driver, is refused.
  const fs::path nowhere = folder / "never-rendered";
  for (const std::string& args : {"assemble " + folder.string() + " --shard 1/4",
                                  "sequence " + folder.string(), "assemble " + nowhere.string()}) {
    const Outcome r = run(args);
    CHECK(r.status == 2);
    CHECK(walk::testing::is_one_line(r.err));
  }
  CHECK_FALSE(fs::exists(nowhere));  // assemble makes no folder
  CHECK_FALSE(fs::exists(nowhere.string() + ".mp4"));
}

TEST_CASE("two runs of the same frame at once both succeed and leave one whole frame") {
  const fs::path folder = fresh_folder("together");
  // The second run starts while the first writes its frame (its temporary is there: an EXR
  // of 640x360 takes a while to encode and read back), and removed it before issue 28:
  // the first then failed, 3 runs in 3.
  const std::string one = kRender +
                          " sequence --figure stick --steps 1 --size 640x360 --spp 1 --noise 0 "
                          "--format both --frames 3-3 --resume -q -o " +
                          folder.string();
  const std::string status_a = (folder / "a.status").string();
  const std::string status_b = (folder / "b.status").string();
  int overlapped = 0;
  for (int round = 0; round < 3; ++round) {
    INFO("round " << round);
    for (const char* ext : {".png", ".exr"}) fs::remove(folder / ("frame_0003" + std::string(ext)));
    const Outcome both = walk::testing::run_command(
        "(" + one + "; echo $? >" + status_a + ") &\n" + "i=0; until ls -A '" + folder.string() +
        "' | grep -q '^\\.frame_0003\\.tmp-' || " +
        "[ $i -ge 2000 ]; do sleep 0.005; i=$((i+1)); done\n" +
        "[ $i -lt 2000 ] && echo overlapped\n" + "(" + one + "; echo $? >" + status_b +
        ") & wait; cat " + status_a + " " + status_b);
    overlapped += both.out.rfind("overlapped\n", 0) == 0;
    CHECK(both.out.substr(both.out.find('\n') + 1) == "0\n0\n");
    CHECK(both.err.empty());
    for (const char* ext : {".png", ".exr"}) {
      const std::string path = (folder / ("frame_0003" + std::string(ext))).string();
      const std::optional<Metadata> m = read_metadata(path);
      REQUIRE(m.has_value());
      CHECK(m->at("walk:partial") == "0");
      CHECK(reads_whole(path));
    }
    CHECK(temporaries_in(folder) == 0);
  }
  CHECK(overlapped > 0);  // the second run did start during the first's write
}
