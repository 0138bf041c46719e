// walk-solve's bad-input contract: one line naming the parameter, its value and the
// allowed range; exit status 2; no output file left behind.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "solver/cli/walk_options.h"
#include "solver/model/timeline.h"
#include "tests/support/shell_run.h"
#include "tests/support/tool_check.h"

namespace {

using Run = walk::testing::ShellRun;
using walk::testing::is_one_line;

// Runs walk-solve with `args`, capturing its standard output and error.
Run walk_solve(const std::string& args) {
  return walk::testing::run_command(std::string(WALK_SOLVE) + " " + args);
}

void check_rejected(const std::string& args, std::initializer_list<const char*> words) {
  const auto out = std::filesystem::temp_directory_path() /
                   ("walk_cli_test_out-" + std::to_string(getpid()) + ".csv");
  std::filesystem::remove(out);
  const Run run = walk_solve(args + " -o " + out.string());
  INFO("walk-solve " << args << "\n -> " << run.err);
  CHECK(run.status == 2);
  CHECK(is_one_line(run.err));
  for (const char* word : words) CHECK(run.err.find(word) != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(out));
}

}  // namespace

TEST_CASE("walk-solve rejects each bad parameter with its value and range") {
  check_rejected("--set L=0", {"L = 0", "[0.05, 5] m"});
  // Issue 14: a leg of 1e-300 m was accepted and its advice read "use s <= 0 m".
  check_rejected("--set L=1e-300", {"L = 1e-300", "[0.05, 5] m"});
  check_rejected("--set L=-1", {"L = -1", "out of range"});
  check_rejected("--set N=0", {"N = 0", "[1, 10000]"});
  check_rejected("--set N=2.5", {"N = 2.5", "whole number"});
  check_rejected("--set theta1=0", {"theta1 = 0", "(0, 90) deg"});
  check_rejected("--set theta1=90", {"theta1 = 90", "(0, 90) deg"});
  check_rejected("--set s=0", {"s = 0", "(0, 20] m"});
  check_rejected("--set dt=0", {"dt = 0", "(0, 1] s"});
  check_rejected("--set dtheta4=0", {"dtheta4 = 0", "(0, 90] deg"});
  check_rejected("--set dtheta4=-1", {"dtheta4 = -1"});
  check_rejected("--set L=nan", {"L = nan", "not a finite number"});
  check_rejected("--set s=inf", {"s = inf", "not a finite number"});
  check_rejected("--set c0=80", {"c0 = 80", "exactly 90"});
  check_rejected("--set w=abc", {"w = 'abc'", "not a number"});
}

TEST_CASE("walk-solve reads a number with a leading plus sign (issue 14: +0.5 was refused)") {
  const Run plus = walk_solve("--set s=+0.45 --set theta1=+40");
  INFO(plus.err);
  CHECK(plus.status == 0);
  CHECK(plus.err.empty());
  check_rejected("--set s=+-0.5", {"s = '+-0.5'", "not a number"});
  check_rejected("--set s=++0.5", {"s = '++0.5'", "not a number"});
}

TEST_CASE("walk-solve refuses a walk over the frame cap before allocating it (issue 14)") {
  // 1000 steps of N = 10000 were ~3·10⁷ frames (≈ 40 GB): std::bad_alloc, exit 1.
  check_rejected("--set N=10000 --set dt=0.00005 --steps 1000",
                 {"frames", std::to_string(walk::kMaxFrames).c_str(), "--steps", "N"});
}

TEST_CASE("walk-solve suggests the nearest name for an unknown parameter") {
  check_rejected("--set thetal=30", {"unknown parameter 'thetal'", "did you mean 'theta1'"});
  check_rejected("--set dtheta=1", {"did you mean 'dtheta4'"});
}

TEST_CASE("walk-solve rejects a step out of reach, saying by how much and what to change") {
  // At α₁ = 72° the hip is at (0.309, 0.951): the farthest reachable ground point is
  // x = 0.309 + √(1 − 0.951²) = 0.309 + 0.309 = 0.618 m; s = 0.8 is out of reach.
  check_rejected("--set s=0.8", {"s = 0.8 m is out of reach", "alpha1 = 72", "use s <= 0.618"});
}

TEST_CASE("walk-solve rejects a fall that tips backward or never falls") {
  check_rejected("--set c1=10", {"tips the body backward", "alpha must not rise above 90"});
  check_rejected("--set c1=0 --set c2=0 --fall pendulum", {"never falls", "c1"});
  // A fall too fast lays the body flat: α = 90 − 3000·0.5 < 0.
  check_rejected("--set c1=-3000", {"lays the body flat"});
}

TEST_CASE("walk-solve rejects unknown figures, modes and step counts") {
  check_rejected("--figure monstre", {"unknown figure 'monstre'", "did you mean 'monster'"});
  check_rejected("--figure Stick", {"unknown figure 'Stick'", "did you mean 'stick'"});
  check_rejected("--ik fast", {"--ik", "unknown IK mode 'fast'", "(allowed: exact, seed)"});
  check_rejected("--ik sed", {"--ik", "did you mean 'seed'"});
  check_rejected("--fall linear", {"--fall", "'linear'", "(allowed: quadratic, pendulum)"});
  check_rejected("--format jsn", {"--format", "did you mean 'json'", "csv, json, bvh"});
  check_rejected("--steps 0", {"--steps = 0", "[1, 1000]"});
  check_rejected("--steps 5000", {"--steps = 5000", "[1, 1000]"});
  check_rejected("--set L", {"not NAME=VALUE"});
}

TEST_CASE("walk-solve refuses --example and --handout without --lesson") {
  // Both act on a lesson; without one they would be silently ignored.
  check_rejected("--example rest-height", {"--example", "--lesson"});
  const auto handout = std::filesystem::temp_directory_path() /
                       ("walk_cli_orphan_handout-" + std::to_string(getpid()));
  std::filesystem::remove_all(handout);
  check_rejected("--handout " + handout.string(), {"--handout", "--lesson"});
  CHECK_FALSE(std::filesystem::exists(handout));
}

TEST_CASE("walk-solve refuses an unwritable output path and leaves nothing") {
  const Run run = walk_solve("-o /nonexistent-dir/walk.csv");
  CHECK(run.status == 2);
  CHECK(is_one_line(run.err));
  CHECK(run.err.find("/nonexistent-dir/walk.csv") != std::string::npos);
}

TEST_CASE("walk-solve writes the contract's CSV header") {
  const auto out = std::filesystem::temp_directory_path() /
                   ("walk_cli_header-" + std::to_string(getpid()) + ".csv");
  const Run run = walk_solve("--steps 1 -o " + out.string());
  REQUIRE(run.status == 0);
  FILE* f = std::fopen(out.c_str(), "r");
  REQUIRE(f);
  std::array<char, 4096> line{};
  REQUIRE(std::fgets(line.data(), line.size(), f));
  std::fclose(f);
  const std::string header = line.data();
  CHECK(header.rfind(
            "frame,step,leg,state,t,alpha_deg,hip_x,hip_y,knee_r_x,knee_r_y,foot_r_x,foot_r_y,"
            "knee_l_x,knee_l_y,foot_l_x,foot_l_y,theta_r_deg,zeta_r_deg,theta_l_deg,zeta_l_deg",
            0) == 0);
}

TEST_CASE("walk-solve --gait natural keeps the contract's columns and adds the feet's (issue 12)") {
  const auto out = std::filesystem::temp_directory_path() /
                   ("walk_cli_natural-" + std::to_string(getpid()) + ".csv");
  const Run run = walk_solve("--figure stick --gait natural --steps 3 -o " + out.string());
  REQUIRE(run.status == 0);
  FILE* f = std::fopen(out.c_str(), "r");
  REQUIRE(f);
  std::array<char, 8192> line{};
  REQUIRE(std::fgets(line.data(), line.size(), f));
  const std::string header = line.data();
  REQUIRE(std::fgets(line.data(), line.size(), f));
  std::fclose(f);
  const std::string first = line.data();
  CHECK(header.rfind(
            "frame,step,leg,state,t,alpha_deg,hip_x,hip_y,knee_r_x,knee_r_y,foot_r_x,foot_r_y,"
            "knee_l_x,knee_l_y,foot_l_x,foot_l_y,theta_r_deg,zeta_r_deg,theta_l_deg,zeta_l_deg",
            0) == 0);
  CHECK(header.find(",heel_r_x,heel_r_y,toe_r_x,toe_r_y,heel_l_x,heel_l_y,toe_l_x,toe_l_y,"
                    "ankle_r_deg,ankle_l_deg,trunk_deg,contact_r,contact_l,pelvis_tilt_deg,") !=
        std::string::npos);
  // Then the gait lab's angles and markers (issue 26), the left toe's last.
  CHECK(header.find(",ankle_dorsiflexion_l_deg,foot_progression_l_deg,rasi_x,") !=
        std::string::npos);
  CHECK(header.ends_with(",ltoe_x,ltoe_y,ltoe_z\n"));
  // The stick person has arms: arm_r_deg and arm_l_deg once, with the other arm columns.
  CHECK(header.find("arm_r_deg") == header.rfind("arm_r_deg"));
  // The first frame stands: rest, both feet flat.
  CHECK(first.find(",rest,") != std::string::npos);
  CHECK(first.find(",flat,flat,") != std::string::npos);
  // A figure without arms writes them in the natural block; the monster is refused.
  const Run monster = walk_solve("--figure monster --gait natural -o " + out.string());
  CHECK(monster.status == 2);
  CHECK(is_one_line(monster.err));
}

namespace {
// The --help line of `option` and the lines that continue it (CLI11 wraps long ones).
std::string help_of(const std::string& option) {
  const std::string help = walk::testing::run_command(std::string(WALK_SOLVE) + " --help").out;
  const size_t at = help.find("  " + option + " ");
  REQUIRE(at != std::string::npos);
  const size_t end = help.find("\n  -", at + 1);
  return help.substr(at, end - at);
}
}  // namespace

TEST_CASE("walk-solve --help shows the defaults and ranges the code uses") {
  const walk::WalkOptions defaults;
  CHECK(help_of("--figure").find("=" + defaults.figure) != std::string::npos);
  CHECK(help_of("--figure").find("{monster,monster2,snowman,stick}") != std::string::npos);
  CHECK(help_of("--steps").find("[1, " + std::to_string(walk::kMaxSteps) +
                                "]=" + std::to_string(defaults.steps)) != std::string::npos);
  CHECK(help_of("--ik").find("=" + defaults.ik) != std::string::npos);
  CHECK(help_of("--fall").find("=" + defaults.fall) != std::string::npos);
}

TEST_CASE("a failing --plot leaves no -o file, and an existing -o file untouched") {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("walk_cli_all_or_none-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "walk.csv";
  // The plot's folder does not exist.
  Run run = walk_solve("-o " + out.string() + " --plot " + (dir / "no" / "p.svg").string());
  CHECK(run.status == 2);
  CHECK(is_one_line(run.err));
  CHECK(run.err.find("no/p.svg") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
  // The plot's path is a folder; the old -o file keeps its contents.
  std::ofstream(out) << "old\n";
  fs::create_directories(dir / "folder.svg");
  run = walk_solve("-o " + out.string() + " --plot " + (dir / "folder.svg").string());
  CHECK(run.status == 2);
  CHECK(is_one_line(run.err));
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() == "old\n");
  // Both writable: both written.
  run = walk_solve("-o " + out.string() + " --plot " + (dir / "p.svg").string());
  CHECK(run.status == 0);
  CHECK(fs::file_size(out) > 100);
  CHECK(fs::file_size(dir / "p.svg") > 100);
  fs::remove_all(dir);
}

TEST_CASE("a long walk-solve write shows a bar on a terminal and nothing into a pipe") {
  // 54 301 frames (over the 20 000 that show progress); the JSON at the frame cap took 12 s
  // with nothing on the screen. CSV here, the quicker of the two writers that show it.
  if (!walk::testing::have_tools({"script"}, "bsdutils")) return;
  const auto dir = std::filesystem::temp_directory_path() /
                   ("walk_cli_test_progress-" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string walk = " --figure stick --steps 300 --set N=60 --set dt=0.0083 --format csv";
  const std::string piped = (dir / "piped.csv").string(), tty = (dir / "tty.csv").string();
  // Not a terminal (standard error into a file, as into a pipe): it stays empty.
  const Run quiet = walk_solve(walk + " -o " + piped);
  CHECK(quiet.status == 0);
  CHECK(quiet.err.empty());
  // Under a terminal (script gives it one): the bar, up to the last frame, then a new line.
  const std::string screen = (dir / "screen.txt").string();
  const std::string command =
      "script -qec '" + std::string(WALK_SOLVE) + walk + " -o " + tty + "' /dev/null >" + screen;
  REQUIRE(std::system(command.c_str()) == 0);
  std::ifstream in(screen);
  const std::string shown((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(shown.find("writing the CSV, frame") != std::string::npos);
  CHECK(shown.find("100%  writing the CSV, frame  54301/54301") != std::string::npos);
  CHECK(shown.find('\r') != std::string::npos);  // redrawn in place
  // The same file either way.
  std::ifstream a(piped), b(tty);
  const std::string a_text((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string b_text((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  CHECK(a_text == b_text);
  CHECK(a_text.size() > 20'000'000);
  std::filesystem::remove_all(dir);
}
