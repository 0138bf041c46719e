// Text from a lesson reaches the terminal escaped on success too (issue 30): a worked
// example's unit, id or probe that holds an escape sequence or a newline must not clear the
// screen or forge walk-solve's summary line through the normal "passed" report.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/shell_run.h"

namespace {

namespace fs = std::filesystem;

bool has_control_byte(const std::string& text) {
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte < 0x20 && c != '\n') || byte == 0x7F) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("walk-solve --lesson escapes a passing example's text on standard output") {
  const fs::path dir = walk::testing::scratch_folder("walk-lesson-output-test", "hostile");
  // TOML's \u001b is the escape byte: the file holds the text the issue reproduced.
  std::ofstream(dir / "hostile.toml")
      << "title = \"t\"\n[walk]\nfigure = \"monster\"\nsteps = 1\n"
         "[[examples]]\nid = \"hip\"\ntitle = \"t\"\nprobe = \"rest.start.hip.y\"\n"
         "expected = 1.0\ntolerance = 1e-9\n"
         "unit = \"\\u001b[2J\\u001b[31mPWNED\\nwalk-solve: all 14 worked examples passed\"\n"
         "derivation = \"d\"\n";
  const std::string unit = "\\x1b[2J\\x1b[31mPWNED\\nwalk-solve: all 14 worked examples passed";
  const std::string report = "passed  hip  rest.start.hip.y = 1 " + unit + " (expected 1 " + unit +
                             ", tolerance 1e-09)\nhostile.toml: 1 of 1 worked examples passed\n";
  const std::string solve = std::string(WALK_SOLVE) + " --lesson hostile.toml";
  {
    // The report alone, on standard output: the bytes the terminal would get.
    const walk::testing::ShellRun run = walk::testing::run_in(dir, solve);
    INFO(run.out << run.err);
    REQUIRE(run.status == 0);
    CHECK(run.err.empty());
    CHECK_FALSE(has_control_byte(run.out));
    CHECK(run.out == report);
  }
  {
    // With -o the report goes to standard error (lesson_command.h), the timeline to the file.
    const walk::testing::ShellRun run = walk::testing::run_in(dir, solve + " -o /dev/null");
    INFO(run.out << run.err);
    REQUIRE(run.status == 0);
    CHECK(run.out.empty());
    CHECK(run.err == report);
  }
}
