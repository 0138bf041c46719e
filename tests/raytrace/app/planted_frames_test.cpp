// An output folder trusts nothing it did not write (issue 30): a symbolic link, FIFO,
// device or folder at a frame's name in `sequence -o DIR`, a turntable's folder, `--resume`
// or `assemble` is refused in one line naming it, exit 2, before any frame is rendered;
// nothing is written through the link, its target is untouched, and a FIFO never holds the
// run (every run here is under `timeout`, so a regression fails instead of hanging).
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "tests/support/shell_run.h"
#include "tests/support/text_file.h"

namespace fs = std::filesystem;

namespace {

const std::string kRender = std::string(WALK_BINARY_DIR) + "/walk-render";
const char* kTiny = " --size 32x18 --spp 1 --noise 0 --steps 1";

// walk-render `args` in `dir`, stopped after 60 s (exit 124) if something holds it.
walk::testing::ShellRun render_in(const fs::path& dir, const std::string& args) {
  return walk::testing::run_in(dir, "timeout 60 " + kRender + " " + args + " -q");
}

// The refusal every planted name gets: exit 2, one line naming the frame and what it is.
void check_refused(const walk::testing::ShellRun& run, const std::string& frame,
                   const std::string& kind) {
  INFO(run.err);
  CHECK(run.status == 2);
  CHECK(walk::testing::is_one_line(run.err));
  CHECK(run.err.find(frame) != std::string::npos);
  CHECK(run.err.find(kind) != std::string::npos);
  CHECK(run.out.empty());
}

// `sequence --frames FRAMES -o seq` refused as check_refused says, with and without --resume,
// the last frame's node named and left what it was (`still_there`). FRAMES is "0-N", N < 10.
void check_sequence_refused(const fs::path& dir, const std::string& frames, const std::string& kind,
                            const std::function<bool(const fs::path&)>& still_there) {
  for (const char* more : {"", " --resume"}) {
    INFO("sequence" << more);
    const std::string last = "seq/frame_000" + frames.substr(frames.size() - 1) + ".png";
    check_refused(render_in(dir, "sequence --frames " + frames + " -o seq" + kTiny + more), last,
                  kind);
    CHECK(still_there(dir / last));
  }
}

// A folder `name` holding seq/ and a file outside it that a link may point at.
fs::path folder_with_outside(const std::string& name) {
  const fs::path dir = walk::testing::scratch_folder("walk-render-planted", name);
  fs::create_directories(dir / "seq");
  std::ofstream(dir / "outside.txt") << "keep\n";
  return dir;
}

}  // namespace

TEST_CASE("sequence refuses a symbolic link at a frame's name and writes nothing through it") {
  const fs::path dir = folder_with_outside("symlink");
  fs::create_symlink("../outside.txt", dir / "seq" / "frame_0001.png");
  check_refused(render_in(dir, "sequence --frames 0-1 -o seq" + std::string(kTiny)),
                "seq/frame_0001.png", "symbolic link");
  CHECK(fs::is_symlink(dir / "seq" / "frame_0001.png"));
  CHECK(walk::testing::read_text(dir / "outside.txt") == "keep\n");
  CHECK_FALSE(fs::exists(dir / "seq" / "frame_0000.png"));  // refused before any work
}

TEST_CASE("sequence refuses a dangling symbolic link at a frame's name and creates nothing") {
  const fs::path dir = folder_with_outside("dangling");
  fs::create_symlink("../planted.png", dir / "seq" / "frame_0000.png");
  check_refused(render_in(dir, "sequence --frames 0-0 -o seq" + std::string(kTiny)),
                "seq/frame_0000.png", "symbolic link");
  CHECK_FALSE(fs::exists(dir / "planted.png"));
  CHECK(fs::is_symlink(dir / "seq" / "frame_0000.png"));
}

TEST_CASE("sequence and --resume refuse a FIFO at a frame's name without blocking on it") {
  const fs::path dir = folder_with_outside("fifo");
  REQUIRE(::mkfifo((dir / "seq" / "frame_0001.png").c_str(), 0644) == 0);
  check_sequence_refused(dir, "0-1", "FIFO", [](const fs::path& p) { return fs::is_fifo(p); });
}

TEST_CASE("sequence refuses a folder at a frame's name in one line") {
  const fs::path dir = folder_with_outside("folder");
  fs::create_directories(dir / "seq" / "frame_0000.png");
  check_sequence_refused(dir, "0-0", "a folder",
                         [](const fs::path& p) { return fs::is_directory(p); });
}

TEST_CASE("sequence refuses a device at a frame's name (a null device made as root)") {
  if (::geteuid() != 0) {
    WARN("not root: no device node can be made; the device case is not checked");
    return;
  }
  const fs::path dir = folder_with_outside("device");
  // The null device's numbers, in the test's own folder (never /dev itself).
  const fs::path node = dir / "seq" / "frame_0000.png";
  REQUIRE(::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0);
  check_sequence_refused(dir, "0-0", "a device", [](const fs::path& p) {
    struct stat info {};
    return ::lstat(p.c_str(), &info) == 0 && S_ISCHR(info.st_mode);
  });
}

TEST_CASE("a turntable's folder refuses a symbolic link at a frame's name") {
  const fs::path dir = folder_with_outside("turntable");
  fs::create_symlink("../outside.txt", dir / "seq" / "frame_0002.png");
  check_refused(render_in(dir, "turntable --turntable-frames 3 -o seq" + std::string(kTiny)),
                "seq/frame_0002.png", "symbolic link");
  CHECK(walk::testing::read_text(dir / "outside.txt") == "keep\n");
}

TEST_CASE("sequence --resume refuses a link at a frame's name, even one to a complete frame") {
  // A link to a frame of this very walk elsewhere is no frame this run wrote: refused,
  // though the frame it points at would pass every other check.
  const fs::path dir = folder_with_outside("link-to-frame");
  const std::string args = "sequence --frames 0-0" + std::string(kTiny);
  REQUIRE(render_in(dir, args + " -o elsewhere").status == 0);
  fs::create_symlink("../elsewhere/frame_0000.png", dir / "seq" / "frame_0000.png");
  check_refused(render_in(dir, args + " --resume -o seq"), "seq/frame_0000.png", "symbolic link");
  CHECK(fs::is_symlink(dir / "seq" / "frame_0000.png"));
}

TEST_CASE("assemble names a FIFO at a frame's name as not a file, without blocking on it") {
  const fs::path dir = folder_with_outside("assemble");
  const std::string args = "--frames 0-1" + std::string(kTiny);
  REQUIRE(render_in(dir, "sequence -o seq " + args).status == 0);
  fs::remove(dir / "seq" / "frame_0001.png");
  REQUIRE(::mkfifo((dir / "seq" / "frame_0001.png").c_str(), 0644) == 0);
  const walk::testing::ShellRun run = render_in(dir, "assemble seq --video seq.mp4 " + args);
  INFO(run.err);
  CHECK(run.status == 2);
  CHECK(run.err.find("seq/frame_0001.png: not a file") != std::string::npos);
  CHECK(run.err.find("1 not a file") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "seq.mp4"));
}

TEST_CASE("a still's -o FILE that the user names still follows its link") {
  // atomic_file.h's contract for a name the user gave: the link kept, its file replaced.
  const fs::path dir = folder_with_outside("user-link");
  fs::create_symlink("real.png", dir / "link.png");
  REQUIRE(render_in(dir, "still -o link.png" + std::string(kTiny)).status == 0);
  CHECK(fs::is_symlink(dir / "link.png"));
  CHECK(fs::file_size(dir / "real.png") > 0);
}

TEST_CASE("sequence --resume renders again a frame hard-linked to a complete frame elsewhere") {
  // Its other name may change it after the check: no frame --resume can prove it wrote.
  const fs::path dir = folder_with_outside("hard-link");
  const std::string args = "sequence --frames 0-0" + std::string(kTiny);
  REQUIRE(render_in(dir, args + " -o elsewhere").status == 0);
  const fs::path theirs = dir / "elsewhere" / "frame_0000.png";
  const std::string before = walk::testing::read_text(theirs);
  fs::create_hard_link(theirs, dir / "seq" / "frame_0000.png");
  const walk::testing::ShellRun run = render_in(dir, args + " --resume -o seq");
  INFO(run.err);
  REQUIRE(run.status == 0);
  CHECK(fs::hard_link_count(dir / "seq" / "frame_0000.png") == 1);  // replaced, not kept
  CHECK(fs::hard_link_count(theirs) == 1);
  CHECK(walk::testing::read_text(theirs) == before);
}

TEST_CASE("assemble refuses a symbolic link at its default video's name, DIR.mp4") {
  // DIR.mp4 beside the folder is a name assemble made up; --video FILE the user's own.
  const fs::path dir = folder_with_outside("default-video");
  const std::string args = "--frames 0-1" + std::string(kTiny);
  REQUIRE(render_in(dir, "sequence -o seq " + args).status == 0);
  fs::create_symlink("outside.txt", dir / "seq.mp4");
  check_refused(render_in(dir, "assemble seq " + args), "seq.mp4", "symbolic link");
  CHECK(walk::testing::read_text(dir / "outside.txt") == "keep\n");
  CHECK(fs::is_symlink(dir / "seq.mp4"));
}
