// A full disk (issue 16): every output of walk-solve (CSV, JSON, BVH, the SVG plot, the HTML
// handout) and walk-preview's PNG snapshot, written onto a full file system, exits non-zero
// with one line saying there is no space, leaves no temporary and keeps the old file as it
// was. The file system is a 64 kB tmpfs mounted in the test's own folder and filled up;
// where mounting is not permitted (no root, a container without CAP_SYS_ADMIN) the tests
// are skipped with a warning.
#include <sys/mount.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "solver/io/process.h"
#include "tests/support/shell_run.h"
#include "tests/support/tool_check.h"

namespace walk {
namespace {

namespace fs = std::filesystem;

using testing::is_one_line;
using testing::read_text;

// A small tmpfs at a fresh folder, unmounted (lazily, so a failed test never leaves it
// busy) when the test ends.
class FullDisk {
 public:
  explicit FullDisk(const std::string& name) {
    base_ = fs::temp_directory_path() / ("walk-disk-full-" + std::to_string(getpid())) / name;
    fs::remove_all(base_);
    fs::create_directories(base_ / "mnt");
    mounted_ = ::mount("tmpfs", mnt().c_str(), "tmpfs", 0, "size=64k") == 0;
    if (!mounted_) reason_ = std::strerror(errno);
  }
  ~FullDisk() {
    if (mounted_) ::umount2(mnt().c_str(), MNT_DETACH);
    std::error_code ignored;
    fs::remove_all(base_, ignored);
  }
  FullDisk(const FullDisk&) = delete;
  FullDisk& operator=(const FullDisk&) = delete;

  bool mounted() const {
    if (!mounted_) WARN("cannot mount a tmpfs (" << reason_ << "); disk-full test skipped");
    return mounted_;
  }
  fs::path mnt() const { return base_ / "mnt"; }

  // An old file to be kept as it is.
  fs::path old_file(const std::string& name) const {
    const fs::path file = mnt() / name;
    fs::create_directories(file.parent_path());
    std::ofstream(file) << "old " << name;
    return file;
  }
  // Fills the file system to the last byte.
  void fill() const {
    std::ofstream filler(mnt() / "filler", std::ios::binary);
    const std::string block(512, 'f');
    while (filler.write(block.data(), std::streamsize(block.size()))) {
    }
  }
  // Every name under the mount (a temporary left behind would show).
  std::set<std::string> names() const {
    std::set<std::string> names;
    for (const auto& entry : fs::recursive_directory_iterator(mnt())) {
      names.insert(fs::relative(entry.path(), mnt()).string());
    }
    return names;
  }

  using Result = testing::ShellRun;
  // Runs `command` (a shell line) with its output captured off the full disk.
  Result run(const std::string& command) const { return testing::run_command(command); }

 private:
  fs::path base_;
  bool mounted_ = false;
  std::string reason_;
};

bool one_line_no_space(const std::string& err, const std::string& name) {
  return err.find(name) != std::string::npos && err.find("No space left") != std::string::npos &&
         is_one_line(err);
}

// walk-solve with `arguments` onto a full disk, the old `target` (under the mount) kept.
void check_solve_output(const std::string& test, const std::string& target,
                        const std::string& arguments) {
  const FullDisk disk(test);
  if (!disk.mounted()) return;
  const fs::path old = disk.old_file(target);
  disk.fill();
  const std::set<std::string> before = disk.names();
  const std::string command =
      std::string(WALK_SOLVE) + " --steps 20 " + arguments + " '" + old.string() + "'";
  const FullDisk::Result run = disk.run(command);
  INFO(command);
  CHECK(run.status == 2);
  INFO(run.err);
  CHECK(one_line_no_space(run.err, target));
  CHECK(disk.names() == before);  // no temporary left
  CHECK(read_text(old) == "old " + target);
}

TEST_CASE("walk-solve's CSV, JSON and BVH onto a full disk: one line, the old file kept",
          "[disk-full]") {
  check_solve_output("csv", "walk.csv", "-o");
  check_solve_output("json", "walk.json", "--format json -o");
  check_solve_output("bvh", "walk.bvh", "--format bvh -o");
}

TEST_CASE("walk-solve --plot onto a full disk: one line, the old SVG kept", "[disk-full]") {
  check_solve_output("svg", "angles.svg", "--plot");
}

TEST_CASE("walk-solve --handout onto a full disk: one line, the old handout kept", "[disk-full]") {
  const FullDisk disk("handout");
  if (!disk.mounted()) return;
  const fs::path index = disk.old_file("handout/index.html");
  const fs::path plot = disk.old_file("handout/angles.svg");
  disk.fill();
  const std::set<std::string> before = disk.names();
  const std::string lesson = std::string(WALK_SOURCE_DIR) + "/lessons/02-lift.toml";
  const FullDisk::Result run = disk.run(std::string(WALK_SOLVE) + " --lesson '" + lesson +
                                        "' --handout '" + (disk.mnt() / "handout").string() + "'");
  CHECK(run.status == 2);
  INFO(run.err);
  CHECK(one_line_no_space(run.err, "handout/"));
  CHECK(disk.names() == before);
  CHECK(read_text(index) == "old handout/index.html");
  CHECK(read_text(plot) == "old handout/angles.svg");

  // A new handout folder that cannot be written is not left behind, empty or half-written.
  const FullDisk::Result fresh = disk.run(std::string(WALK_SOLVE) + " --lesson '" + lesson +
                                          "' --handout '" + (disk.mnt() / "new").string() + "'");
  CHECK(fresh.status == 2);
  CHECK_FALSE(fs::exists(disk.mnt() / "new"));
}

TEST_CASE("walk-preview --snapshot onto a full disk: one line, the old PNG kept", "[disk-full]") {
  const std::string preview = std::string(WALK_BINARY_DIR) + "/walk-preview";
  if (!fs::exists(preview)) {
    WARN("walk-preview is not built; skipped");
    return;
  }
  if (!testing::have_tools({"xvfb-run"}, "xvfb")) return;
  const FullDisk disk("png");
  if (!disk.mounted()) return;
  const fs::path old = disk.old_file("snap.png");
  disk.fill();
  const std::set<std::string> before = disk.names();
  const FullDisk::Result run =
      disk.run("xvfb-run -a -n " + std::to_string(100 + getpid() % 5000) + " " + preview +
               " --snapshot '" + old.string() + "' --size 256x256");
  CHECK(run.status == 2);
  INFO(run.err);
  CHECK(run.err.find("snap.png") != std::string::npos);
  CHECK(is_one_line(run.err));
  // The image writer walk-render uses too (solver/io/image_file.h) names the full disk; it
  // said "does not read back" of the cut file when OIIO wrote it.
  CHECK(run.err.rfind("walk-preview: no space left writing " + old.string() + " (", 0) == 0);
  CHECK(disk.names() == before);
  CHECK(read_text(old) == "old snap.png");
}

}  // namespace
}  // namespace walk
