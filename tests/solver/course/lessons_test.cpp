// Every worked example of every lesson in lessons/ as its own test case, registered when
// the binary starts (Catch2's AutoReg with a stateful invoker), so that catch_discover_tests
// hands ctest one test per example. A lesson that does not load is one failing test.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <set>
#include <string>

#include "solver/base/input_error.h"
#include "solver/course/lesson.h"
#include "solver/course/lesson_check.h"
#include "solver/course/probe.h"
#include "tests/support/text_file.h"

namespace {

namespace fs = std::filesystem;

// Catch2 keeps only references to test names: they live here for the program's life.
std::deque<std::string>& names() {
  static std::deque<std::string> storage;
  return storage;
}

class LessonLoads : public Catch::ITestInvoker {
 public:
  explicit LessonLoads(std::string path) : path_(std::move(path)) {}
  void invoke() const override {
    INFO(path_);
    try {
      const walk::Lesson lesson = walk::load_lesson(path_);
      CHECK_FALSE(lesson.title.empty());
      CHECK_FALSE(lesson.examples.empty());
      // A narrative for every state of the lesson's gait: the seed's rest, lift, step and
      // pull-up, or the natural gait's rest, double and single support.
      CHECK(lesson.states.size() == (lesson.walk.gait == walk::Gait::Seed ? 4u : 3u));
      CHECK_FALSE(lesson.questions.empty());
    } catch (const walk::InputError& e) {
      FAIL(e.what());
    }
  }

 private:
  std::string path_;
};

class ExampleHolds : public Catch::ITestInvoker {
 public:
  ExampleHolds(std::string path, std::string id) : path_(std::move(path)), id_(std::move(id)) {}
  void invoke() const override {
    const walk::Lesson lesson = walk::load_lesson(path_);
    const walk::LessonReport report = walk::check_lesson(lesson, id_);
    REQUIRE(report.results.size() == 1);
    const walk::ExampleResult& r = report.results.front();
    INFO(walk::format_report(lesson, report));
    INFO("derivation: " << r.example->derivation);
    CHECK(r.error.empty());
    CHECK(r.passed);
  }

 private:
  std::string path_, id_;
};

const walk::Lesson* try_load(const std::string& path) {
  static std::deque<walk::Lesson> loaded;
  try {
    loaded.push_back(walk::load_lesson(path));
    return &loaded.back();
  } catch (const walk::InputError&) {
    return nullptr;  // the "loads" test reports it
  }
}

void add(Catch::ITestInvoker* invoker, const std::string& name, const char* tags) {
  names().push_back(name);
  const std::string& stored = names().back();
  Catch::AutoReg(invoker, CATCH_INTERNAL_LINEINFO, Catch::StringRef(),
                 Catch::NameAndTags{Catch::StringRef(stored.c_str(), stored.size()), tags});
}

// Runs before main(): one test per lesson file and one per worked example.
const bool registered = [] {
  for (const fs::path& file : walk::testing::lesson_files()) {
    const std::string path = file.string();
    const std::string stem = file.stem().string();
    add(new LessonLoads(path), "lesson " + stem + " loads", "[lessons]");
    if (const walk::Lesson* lesson = try_load(path)) {
      for (const walk::LessonExample& e : lesson->examples) {
        // A known solver bug is reported (the test runs and prints its failure) but does not
        // fail the suite; walk-solve --lesson still counts it as failed.
        add(new ExampleHolds(path, e.id), "example " + stem + "/" + e.id,
            e.solver_bug.empty() ? "[lessons][example]" : "[lessons][example][!mayfail]");
      }
    }
  }
  return true;
}();

}  // namespace

TEST_CASE(
    "the course covers every equation, both fall models, both IK modes, every figure, both gaits",
    "[lessons]") {
  std::set<int> equations;
  std::set<std::string> falls, modes, figures, gaits;
  size_t examples = 0;
  const auto files = walk::testing::lesson_files();
  CHECK(files.size() >= 9);
  for (const fs::path& file : files) {
    const walk::Lesson lesson = walk::load_lesson(file.string());
    for (const walk::LessonExample& e : lesson.examples) {
      ++examples;
      equations.insert(e.equations.begin(), e.equations.end());
      const walk::WalkSpec spec = lesson.example_walk(e);
      figures.insert(std::string(walk::figure_name(spec.figure)));
      gaits.insert(walk::gait_name(spec.gait));
      // The fall and the IK mode only matter to probes that read a solved walk (or the
      // pendulum's own quantities).
      const walk::Probe probe = walk::parse_probe(e.probe);
      if (walk::probe_reads_timeline(probe)) {
        modes.insert(walk::ik_mode_name(spec.ik));
        falls.insert(walk::fall_model_name(spec.fall));
      }
    }
  }
  CHECK(examples >= 40);
  for (int k = 1; k <= 14; ++k) {
    INFO("equation " << k);
    CHECK(equations.count(k) == 1);
  }
  CHECK(falls == std::set<std::string>{"pendulum", "quadratic"});
  CHECK(modes == std::set<std::string>{"exact", "seed"});
  CHECK(figures == std::set<std::string>{"monster", "monster2", "snowman", "stick"});
  CHECK(gaits == std::set<std::string>{"natural", "seed"});
}
