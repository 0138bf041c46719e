// A lesson may walk the natural gait: `gait` in [walk] and in an example's inputs, and
// narratives for its phases (double, single).
#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "solver/base/input_error.h"
#include "solver/course/lesson.h"
#include "solver/course/lesson_check.h"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir =
      fs::temp_directory_path() / ("walk-lesson-gait-test-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// Two steps of the stick person; the seed's last frame is at 152 · 0.02 = 3.04 s.
const std::string kNatural = R"(title = "t"
[walk]
figure = "stick"
gait = "natural"
steps = 2

[states.double]
narrative = "both feet down"
[states.single]
narrative = "one foot down"

[[examples]]
id = "seed-time"
title = "the seed's walk takes 3.04 s"
probe = "walk.end.time"
inputs = { gait = "seed" }
expected = 3.04
tolerance = 1e-9
derivation = "1 + 2 (3 · 25 + 1) = 153 frames, the last at 152 · 0.02 s"

[[examples]]
id = "natural-end"
title = "the natural walk ends one step on"
probe = "walk.end.hip.x - natural.step"
expected = 0
tolerance = 1e-9
derivation = "(K − 1) S with K = 2"
)";

}  // namespace

TEST_CASE("a lesson's walk may be the natural gait, with narratives for its phases", "[lessons]") {
  const walk::Lesson lesson = walk::load_lesson(write_temp("natural.toml", kNatural));
  CHECK(lesson.walk.gait == walk::Gait::Natural);
  REQUIRE(lesson.states.size() == 2);
  CHECK(lesson.states[0].state == walk::StateKind::Double);
  CHECK(lesson.states[1].state == walk::StateKind::Single);
  REQUIRE(lesson.examples.size() == 2);
  CHECK(lesson.example_walk(lesson.examples[0]).gait == walk::Gait::Seed);
  CHECK(lesson.examples[0].inputs.describe() == "gait = seed");
}

TEST_CASE(
    "the checker solves the seed's walk and the natural one apart, even with equal "
    "parameters",
    "[lessons]") {
  const walk::Lesson lesson = walk::load_lesson(write_temp("both.toml", kNatural));
  const walk::LessonReport report = walk::check_lesson(lesson);
  REQUIRE(report.results.size() == 2);
  for (const walk::ExampleResult& r : report.results) {
    INFO(walk::format_report(lesson, report));
    CHECK(r.error.empty());
    CHECK(r.passed);
  }
}

TEST_CASE("a misspelt gait is refused with the line and the nearest name", "[lessons]") {
  std::string text = kNatural;
  text.replace(text.find("\"natural\""), 9, "\"natral\"");
  CHECK_THROWS_WITH(walk::load_lesson(write_temp("gait.toml", text)),
                    Contains(":2:") && Contains("did you mean 'natural'?"));
}
