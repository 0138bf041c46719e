// walk-solve's standard output is checked as a file is (issue 30's second finding): a full
// disk, a closed descriptor or a reader that leaves never end in exit 0 over a cut output.
#include "solver/io/standard_output.h"

#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/shell_run.h"

namespace {

using walk::testing::is_one_line;
using walk::testing::run_command;

const std::string kSolve = std::string("'") + WALK_SOLVE + "'";

}  // namespace

TEST_CASE("walk-solve onto a full device: one line naming standard output, exit 2") {
  // A full device of the test's own (mknod, as root), never /dev/full itself: every write
  // to it fails with ENOSPC, as a full disk's does once its last block is taken.
  const std::filesystem::path dir = walk::testing::scratch_folder("walk-stdout-test", "full");
  const std::filesystem::path full = dir / "full";
  REQUIRE(::mknod(full.c_str(), S_IFCHR | 0666, makedev(1, 7)) == 0);
  for (const std::string& args :
       std::vector<std::string>{"--steps 100", "--steps 1 --format json", "--help",
                                "--steps 1 --report -o " + (dir / "w.csv").string()}) {
    INFO("walk-solve " << args << " > full");
    const auto run = run_command(kSolve + " " + args + " >'" + full.string() + "'");
    CHECK(run.status == 2);
    CHECK(is_one_line(run.err));
    CHECK(run.err == "walk-solve: standard output: No space left on device\n");
  }
  // The report failed: its -o file (written last, after standard output) is not there.
  CHECK_FALSE(std::filesystem::exists(dir / "w.csv"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("walk-solve with standard output closed: one line, exit 2") {
  const auto run = run_command(kSolve + " --steps 1 >&-");
  CHECK(run.status == 2);
  CHECK(run.err == "walk-solve: standard output: Bad file descriptor\n");
  // Nothing to print (-o): nothing fails.
  const std::filesystem::path dir = walk::testing::scratch_folder("walk-stdout-test", "closed");
  const auto quiet = run_command(kSolve + " --steps 1 -o '" + (dir / "w.csv").string() + "' >&-");
  CHECK(quiet.status == 0);
  CHECK(quiet.err.empty());
  CHECK(std::filesystem::file_size(dir / "w.csv") > 0);
  std::filesystem::remove_all(dir);
}

TEST_CASE("walk-solve into a reader that leaves: quiet and non-zero, as coreutils are") {
  // `head -c 1` reads one byte and exits; the next write gets SIGPIPE. The shell's status of
  // the pipeline's first command (PIPESTATUS) is 128 + 13.
  const auto run = run_command("bash -c '" + std::string(WALK_SOLVE) +
                               " --steps 100 | head -c 1 >/dev/null; exit ${PIPESTATUS[0]}'");
  CHECK(run.status == 128 + 13);
  CHECK(run.err.empty());
}

TEST_CASE("walk-solve's whole timeline reaches standard output, byte for byte as -o writes it") {
  const std::filesystem::path dir = walk::testing::scratch_folder("walk-stdout-test", "same");
  const auto file = run_command(kSolve + " --steps 20 -o '" + (dir / "w.csv").string() + "'");
  const auto piped = run_command(kSolve + " --steps 20");
  REQUIRE(file.status == 0);
  REQUIRE(piped.status == 0);
  CHECK(piped.out == walk::testing::read_text(dir / "w.csv"));
  CHECK(piped.out.size() > 100'000);  // more than one pipe buffer: the write loop's turns
  std::filesystem::remove_all(dir);
}
