// walk-solve on hostile command lines (issue 16): empty values, a folder or a FIFO as
// lesson, names that would forge a line or drive the terminal, output names the system
// refuses. Each is one line on standard error, exit status 2, and no file left.
#include <sys/stat.h>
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

namespace {

namespace fs = std::filesystem;

using Run = walk::testing::ShellRun;
using walk::testing::is_one_line;

fs::path scratch(const std::string& name) {
  return walk::testing::scratch_folder("walk-solve-hostile", name);
}

// walk-solve ARGS in `dir`, through bash (for $'...'), with a time limit: a FIFO must not
// block it. Its output is captured outside `dir`, which holds only what walk-solve wrote.
Run walk_solve_in(const fs::path& dir, const std::string& args) {
  return walk::testing::run_command("cd '" + dir.string() + "' && timeout 20 bash -c \"" +
                                    std::string(WALK_SOLVE) + " " + args + "\"");
}

bool has_control_byte(const std::string& text) {
  for (size_t i = 0; i + 1 < text.size(); ++i) {  // the final newline aside
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x20 || byte == 0x7F) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("walk-solve refuses hostile options in one clean line with exit 2 and no file") {
  const fs::path dir = scratch("options");
  fs::create_directories(dir / "folder.toml");
  REQUIRE(::mkfifo((dir / "pipe.toml").c_str(), 0600) == 0);
  std::ofstream(dir / "degree.toml") << "title = \"t\"\n[walk]\nfigure = \"monster\"\n"
                                        "[walk.params]\ntheta1 = 40°\n";
  const std::string long_name(300, 'a');
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--lesson ''", "--lesson needs a value"},
      {"-o '' --figure stick", "--output needs a value"},
      {"--plot ''", "--plot"},
      {"--lesson folder.toml -o out.csv", "--lesson 'folder.toml' is a folder, not a lesson file"},
      {"--lesson pipe.toml -o out.csv", "--lesson 'pipe.toml' is a named pipe, not a lesson file"},
      {"--lesson degree.toml -o out.csv", "degree.toml:5:12: '°' outside a string or a comment"},
      {"--figure $'stick\\nwalk-solve: all good' -o out.csv", "'stick\\nwalk-solve: all good'"},
      {"--set $'theta1\\x1b[2J=3' -o out.csv", "'theta1\\x1b[2J'"},
      {"--set $'theta1=3\\x1b[2J' -o out.csv", "'3\\x1b[2J' is not a number"},
      {"--ik $'exact\\r' -o out.csv", "'exact\\r'"},
      {"-o " + long_name + ".csv", "File name too long"},
      {"-o .", "cannot write '.': it is a folder"},
      {"-o " + (dir / "folder.toml").string(), "it is a folder"},
  };
  for (const auto& [args, words] : cases) {
    INFO("walk-solve " << args);
    const Run run = walk_solve_in(dir, args);
    INFO(run.err);
    CHECK(run.status == 2);
    CHECK(is_one_line(run.err));
    CHECK_FALSE(has_control_byte(run.err));
    CHECK(run.err.find(words) != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "out.csv"));
  }
  // A huge value (the largest one argument may be is 128 kB) makes no huge line.
  const Run huge = walk_solve_in(dir, "--figure " + std::string(100000, 'x'));
  CHECK(huge.status == 2);
  CHECK(huge.err.size() < 400);
}
