// The three programs' -o onto the targets a user gives it: a device node (it stays a
// device), a symlink (it stays a link, its file is written), a file's mode (kept) and a
// link to /dev/full (one line naming it, exit status 2, nothing left). walk-render and
// walk-preview are not dependencies of io_tests: a missing one is skipped with a warning.
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <catch2/catch.hpp>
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

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

// A folder holding the targets: a /dev/null node, a link to /dev/full, a file and a link to it.
struct Targets {
  fs::path dir;
  explicit Targets(const std::string& name) {
    dir = fs::temp_directory_path() / ("walk-atomic-cli-" + std::to_string(getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir / "real");
  }
  ~Targets() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  fs::path device(const std::string& name) const {
    const fs::path node = dir / name;
    REQUIRE(::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) == 0);
    return node;
  }
  fs::path full(const std::string& name) const {
    fs::create_symlink("/dev/full", dir / name);
    return dir / name;
  }
  fs::path link(const std::string& name) const {
    fs::create_symlink("real/" + name, dir / name);
    return dir / name;
  }
  Result run(std::vector<std::string> argv) const {
    const fs::path log = dir / "run.log";
    Result result;
    result.status = run_process(argv, {log.string()});
    result.output = testing::read_text(log);
    fs::remove(log);
    return result;
  }
  std::set<std::string> names() const {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename());
    for (const auto& entry : fs::directory_iterator(dir / "real")) {
      names.insert("real/" + entry.path().filename().string());
    }
    return names;
  }
};

std::string binary(const std::string& name) {
  return std::string(WALK_BINARY_DIR) + "/" + name;
}

bool have(const std::string& program) {
  if (fs::exists(program)) return true;
  WARN(program << " is not built; skipped (build it, or make io_tests depend on it)");
  return false;
}

bool one_line_naming(const std::string& output, const std::string& name) {
  return output.find(name) != std::string::npos &&
         output.find("No space left") != std::string::npos && testing::is_one_line(output);
}

bool starts_with(const fs::path& file, const std::string& head) {
  std::ifstream in(file, std::ios::binary);
  std::string got(head.size(), '\0');
  in.read(got.data(), std::streamsize(got.size()));
  return in && got == head;
}

const std::string kPngSignature = "\x89PNG\r\n\x1a\n";

TEST_CASE("walk-solve -o onto a device, a link, a kept mode and /dev/full") {
  const Targets t("solve");
  const std::vector<std::string> walk = {WALK_SOLVE, "--figure", "stick", "-o"};
  auto with = [&](const fs::path& target) {
    std::vector<std::string> argv = walk;
    argv.push_back(target.string());
    return t.run(argv);
  };
  const fs::path null = t.device("null");
  CHECK(with(null).status == 0);
  CHECK(fs::is_character_file(null));

  const fs::path link = t.link("walk.csv");
  CHECK(with(link).status == 0);
  CHECK(fs::is_symlink(link));
  CHECK(starts_with(t.dir / "real" / "walk.csv", "frame,step,leg,state"));

  const fs::path kept = t.dir / "private.csv";
  std::ofstream(kept) << "old";
  REQUIRE(::chmod(kept.c_str(), 0600) == 0);
  CHECK(with(kept).status == 0);
  struct stat info {};
  REQUIRE(::stat(kept.c_str(), &info) == 0);
  CHECK((info.st_mode & 07777) == 0600);
  CHECK(starts_with(kept, "frame,"));

  const Result full = with(t.full("full.csv"));
  CHECK(full.status == 2);
  CHECK(one_line_naming(full.output, "full.csv"));
  CHECK(t.names() == std::set<std::string>{"real", "null", "walk.csv", "real/walk.csv",
                                           "private.csv", "full.csv"});
}

TEST_CASE("walk-render still -o onto a device, a link and /dev/full") {
  const std::string render = binary("walk-render");
  if (!have(render)) return;
  const Targets t("render");
  auto with = [&](const fs::path& target) {
    return t.run(
        {render, "still", "--quiet", "--size", "64x36", "--spp", "1", "-o", target.string()});
  };
  const fs::path null = t.device("null.png");
  CHECK(with(null).status == 0);
  CHECK(fs::is_character_file(null));

  const fs::path link = t.link("still.png");
  CHECK(with(link).status == 0);
  CHECK(fs::is_symlink(link));
  CHECK(starts_with(t.dir / "real" / "still.png", kPngSignature));

  const fs::path exr = t.link("still.exr");
  CHECK(with(exr).status == 0);
  CHECK(fs::is_symlink(exr));
  CHECK(starts_with(t.dir / "real" / "still.exr", "\x76\x2f\x31\x01"));  // OpenEXR's magic

  const Result full = with(t.full("full.png"));
  CHECK(full.status == 2);
  CHECK(one_line_naming(full.output, "full.png"));
  CHECK(t.names() == std::set<std::string>{"real", "null.png", "still.png", "real/still.png",
                                           "still.exr", "real/still.exr", "full.png"});
}

TEST_CASE("walk-preview --snapshot onto a device, a link and /dev/full") {
  const std::string preview = binary("walk-preview");
  if (!have(preview)) return;
  if (!testing::have_tools({"xvfb-run"}, "xvfb")) return;
  const Targets t("preview");
  auto with = [&](const fs::path& target) {
    // -n: parallel tests start on different server numbers; -a still finds a free one.
    return t.run({"xvfb-run", "-a", "-n", std::to_string(100 + getpid() % 5000), "-s",
                  "-screen 0 1280x1024x24 -noreset", preview, "--snapshot", target.string(),
                  "--size", "64x64"});
  };
  const fs::path null = t.device("null.png");
  CHECK(with(null).status == 0);
  CHECK(fs::is_character_file(null));

  const fs::path link = t.link("snap.png");
  CHECK(with(link).status == 0);
  CHECK(fs::is_symlink(link));
  CHECK(starts_with(t.dir / "real" / "snap.png", kPngSignature));

  const Result full = with(t.full("full.png"));
  CHECK(full.status == 2);
  CHECK(one_line_naming(full.output, "full.png"));
  CHECK(t.names() ==
        std::set<std::string>{"real", "null.png", "snap.png", "real/snap.png", "full.png"});
}

}  // namespace
}  // namespace walk
