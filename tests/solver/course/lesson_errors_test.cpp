// The checker can fail, and bad lesson files get one-line errors with file, line and key.
#include <unistd.h>

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "solver/base/input_error.h"
#include "solver/course/lesson.h"
#include "solver/course/lesson_check.h"
#include "tests/support/shell_run.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;
using walk::testing::read_text;

// Writes `text` to a fresh file in the temporary folder and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("walk-lessons-test-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

// The message load_lesson throws for `text`.
std::string load_error(const std::string& name, const std::string& text) {
  const std::string path = write_temp(name, text);
  try {
    walk::load_lesson(path);
  } catch (const walk::InputError& e) {
    const std::string message = e.what();
    CHECK(message.find('\n') == std::string::npos);  // one line
    CHECK(message.rfind(path + ":", 0) == 0);        // starts with FILE:
    return message;
  }
  FAIL("no error for " << name);
  return "";
}

const std::string kMinimal = R"(title = "t"
[walk]
figure = "monster"
[walk.params]
theta1 = 40

[[examples]]
id = "x1"
title = "x1"
probe = "lift_end.x"
expected = 0.321393804843
tolerance = 1e-9
derivation = "L sin 40°"
)";

std::string lift_lesson() {
  return read_text(fs::path(WALK_SOURCE_DIR) / "lessons" / "02-lift.toml");
}

int run(const std::string& command) {
  return walk::testing::run_command(command).status;
}

}  // namespace

TEST_CASE("a deliberately wrong expected value in a copy of a lesson is reported as failed",
          "[lessons]") {
  const std::string wrong =
      replace_once(lift_lesson(), "expected = 0.321393804843", "expected = 0.331393804843");
  const std::string path = write_temp("wrong-value.toml", wrong);
  const walk::Lesson lesson = walk::load_lesson(path);
  const walk::LessonReport report = walk::check_lesson(lesson);
  CHECK_FALSE(report.ok());
  CHECK(report.failed == 1);
  CHECK(report.passed == static_cast<int>(lesson.examples.size()) - 1);
  const walk::ExampleResult& first = report.results.front();
  CHECK(first.example->id == "lift-end-x");
  CHECK_FALSE(first.passed);
  CHECK(first.actual == Approx(0.321393804843).margin(1e-9));
  const std::string text = walk::format_report(lesson, report);
  CHECK(text.find("FAILED  lift-end-x") != std::string::npos);
  CHECK(text.find("expected 0.331393804843") != std::string::npos);

  // walk-solve --lesson says so too, and exits 1.
  const std::string out = write_temp("wrong-value.out", "");
  CHECK(run(std::string(WALK_SOLVE) + " --lesson " + path + " > " + out + " 2>&1") == 1);
  CHECK(read_text(out).find("FAILED  lift-end-x") != std::string::npos);
  CHECK(run(std::string(WALK_SOLVE) + " --lesson " + path + " --example lift-end-y > " + out +
            " 2>&1") == 0);
}

TEST_CASE("a bad lesson file gets one line naming file, line, key and the nearest valid key",
          "[lessons]") {
  SECTION("TOML syntax error") {
    const std::string m = load_error("syntax.toml", "title = \"t\"\n[walk\nfigure = 1\n");
    CHECK(m.find(":2:") != std::string::npos);
  }
  SECTION("unknown top-level key") {
    const std::string m = load_error("unknown.toml", replace_once(kMinimal, "title", "titel"));
    CHECK(m.find(":1: unknown key 'titel'; did you mean 'title'?") != std::string::npos);
  }
  SECTION("unknown example key") {
    const std::string m =
        load_error("unknown-ex.toml", replace_once(kMinimal, "tolerance =", "tolerence ="));
    CHECK(m.find(":12:") != std::string::npos);
    CHECK(m.find("'examples.tolerence'; did you mean 'tolerance'?") != std::string::npos);
  }
  SECTION("unknown parameter") {
    const std::string m = load_error("param.toml", replace_once(kMinimal, "theta1", "thetal"));
    CHECK(m.find(":5:") != std::string::npos);
    CHECK(m.find("did you mean 'theta1'?") != std::string::npos);
  }
  SECTION("value out of range") {
    const std::string m =
        load_error("range.toml", replace_once(kMinimal, "theta1 = 40", "theta1 = 95"));
    CHECK(m.find(":5:") != std::string::npos);
    CHECK(m.find("theta1 = 95 is out of range; allowed (0, 90) deg") != std::string::npos);
  }
  SECTION("missing field") {
    const std::string m =
        load_error("missing.toml", replace_once(kMinimal, "expected = 0.321393804843\n", ""));
    CHECK(m.find(":7: missing 'examples.(id 'x1').expected'") != std::string::npos);
  }
  SECTION("non-positive tolerance") {
    const std::string m =
        load_error("tolerance.toml", replace_once(kMinimal, "tolerance = 1e-9", "tolerance = 0"));
    CHECK(m.find(":12:") != std::string::npos);
    CHECK(m.find("tolerance = 0 is out of range") != std::string::npos);
  }
  SECTION("misspelt probe") {
    const std::string m =
        load_error("probe.toml", replace_once(kMinimal, "lift_end.x", "lift_edn.x"));
    CHECK(m.find(":10:") != std::string::npos);
    CHECK(m.find("did you mean 'lift_end'?") != std::string::npos);
  }
  SECTION("unknown figure") {
    const std::string m =
        load_error("figure.toml", replace_once(kMinimal, "\"monster\"", "\"monstr\""));
    CHECK(m.find(":2:") != std::string::npos);
    CHECK(m.find("did you mean 'monster'?") != std::string::npos);
  }
  SECTION("unknown state") {
    const std::string m = load_error("state.toml", kMinimal + "[states.lfit]\nnarrative = \"n\"\n");
    CHECK(m.find("unknown key 'states.lfit'; did you mean 'lift'?") != std::string::npos);
  }
  SECTION("an example id used twice") {
    const std::string twice = kMinimal + kMinimal.substr(kMinimal.find("[[examples]]"));
    CHECK(load_error("twice.toml", twice).find("'x1' is used twice") != std::string::npos);
  }
}

TEST_CASE("a probe that names an unknown quantity fails its example with a suggestion",
          "[lessons]") {
  const std::string path =
      write_temp("bad-quantity.toml", replace_once(kMinimal, "lift_end.x", "lift.end.foot_r.xx"));
  const walk::Lesson lesson = walk::load_lesson(path);  // the head is fine; the rest is checked
  const walk::LessonReport report = walk::check_lesson(lesson);
  REQUIRE(report.results.size() == 1);
  CHECK_FALSE(report.results[0].passed);
  CHECK(report.results[0].error.find("'xx' is not a coordinate") != std::string::npos);
  CHECK_THROWS_WITH(walk::check_lesson(lesson, "x2"), Catch::Contains("did you mean 'x1'?"));
}
