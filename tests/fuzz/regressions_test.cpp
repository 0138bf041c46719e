// Every saved fuzzer finding, tests/fuzz/regressions/<harness>/<file>, through the reader
// its harness feeds (readers.h), as its own test case: the reader must load it or refuse it
// with one InputError, never crash. A file whose name starts with "refuse-" must be refused.
// regressions/mayfail.txt names the findings whose fix is still on another branch: their
// tests are tagged [!mayfail] (they run and print their failure but pass the suite).
#include <catch2/catch.hpp>

#include <deque>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <sstream>
#include <string>

#include "solver/base/input_error.h"
#include "solver/course/lesson.h"
#include "solver/course/lesson_check.h"
#include "tests/fuzz/readers.h"

namespace {

namespace fs = std::filesystem;

const fs::path kRegressions = fs::path(WALK_SOURCE_DIR) / "tests/fuzz/regressions";

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A loaded lesson's worked examples are run too: the probes are read at load time but
// evaluated only here, and an out-of-range one must be reported, not undefined behaviour.
bool lesson_loads_and_checks(const std::string& text) {
  const std::string scratch = (fs::path(WALK_BINARY_DIR) / "fuzz_regression_lesson.toml").string();
  if (!walk::fuzz::feed_lesson(text, scratch)) return false;
  walk::check_lesson(walk::load_lesson(scratch));
  return true;
}

struct Harness {
  const char* folder;
  bool built;  // this build has the reader (walk-render and walk-preview are options)
  std::function<bool(const std::string&)> feed;  // true: accepted; false: InputError
};

const Harness kHarnesses[] = {
    {"lesson", true, lesson_loads_and_checks},
    {"scene", WALK_HAVE_RENDER,
     [](const std::string& text) { return walk::fuzz::feed_scene(text); }},
    {"solve_args", true, [](const std::string& text) { return walk::fuzz::feed_solve_args(text); }},
    {"png", true, [](const std::string& bytes) { return walk::fuzz::feed_png(bytes); }},
    {"render_args", WALK_HAVE_RENDER,
     [](const std::string& text) { return walk::fuzz::feed_render_args(text); }},
    {"preview_args", WALK_HAVE_PREVIEW,
     [](const std::string& text) { return walk::fuzz::feed_preview_args(text); }},
};

class FindingHolds : public Catch::ITestInvoker {
 public:
  FindingHolds(const Harness& harness, fs::path file) : harness_(harness), file_(std::move(file)) {}
  void invoke() const override {
    INFO(file_.string());
    const bool must_refuse = file_.filename().string().rfind("refuse-", 0) == 0;
    bool accepted = false;
    REQUIRE_NOTHROW(accepted = harness_.feed(read_bytes(file_)));
    if (must_refuse) CHECK_FALSE(accepted);
  }

 private:
  const Harness& harness_;
  fs::path file_;
};

// "<harness>/<file>" of every finding whose fix has not landed on this branch yet.
std::set<std::string> may_fail() {
  std::set<std::string> names;
  std::ifstream in(kRegressions / "mayfail.txt");
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string name;
    if (words >> name && name[0] != '#') names.insert(name);
  }
  return names;
}

// Runs before main(): one test per saved finding.
const bool registered = [] {
  static std::deque<std::string> names;  // Catch2 keeps only references to test names
  const std::set<std::string> failing = may_fail();
  for (const Harness& harness : kHarnesses) {
    const fs::path folder = kRegressions / harness.folder;
    if (!harness.built || !fs::is_directory(folder)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      const std::string name = std::string(harness.folder) + "/" + entry.path().filename().string();
      names.push_back("fuzz finding " + name);
      const char* tags = failing.count(name) ? "[fuzz][!mayfail]" : "[fuzz]";
      Catch::AutoReg(
          new FindingHolds(harness, entry.path()), CATCH_INTERNAL_LINEINFO, Catch::StringRef(),
          Catch::NameAndTags{Catch::StringRef(names.back().c_str(), names.back().size()), tags});
    }
  }
  return true;
}();

}  // namespace
