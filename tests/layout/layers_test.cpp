// The layering of docs/design.md, checked two ways: by the build (a model file that includes
// an I/O header does not compile, since walk_model publishes only its own folder; see the
// layer_probe tests in tests/CMakeLists.txt) and here, over every source file, by reading
// each #include against the folder rules.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Rule {
  std::string folder;                  // a source folder (its files, not its subfolders)
  std::vector<std::string> may_quote;  // folders whose headers it may include ("x/y.h")
  bool system_libraries;               // may include <...> beyond the standard library and Eigen
};

// Lowest layer first. A folder may include its own headers and those of the folders listed.
const std::vector<Rule> kRules = {
    {"solver/base", {"solver/base"}, true},
    {"solver/model", {"solver/base", "solver/model"}, false},
    {"solver/io", {"solver/base", "solver/model", "solver/io"}, true},
    {"solver/course", {"solver/base", "solver/model", "solver/io", "solver/course"}, true},
    {"solver/cli",
     {"solver/base", "solver/model", "solver/io", "solver/course", "solver/cli"},
     true},
    {"raytrace", {"raytrace"}, true},
    {"raytrace/app",
     {"solver/base", "solver/model", "solver/io", "solver/course", "solver/cli", "raytrace",
      "raytrace/app"},
     true},
    {"preview",
     {"solver/base", "solver/model", "solver/io", "solver/course", "solver/cli", "preview"},
     true},
    {"preview/gl",
     {"solver/base", "solver/model", "solver/io", "solver/course", "solver/cli", "preview",
      "preview/gl"},
     true},
};

std::string folder_of(const std::string& include) {
  const auto slash = include.rfind('/');
  return slash == std::string::npos ? "" : include.substr(0, slash);
}

// The standard library's headers have no extension; Eigen's are <Eigen/...>.
bool standard_or_eigen(const std::string& header) {
  return header.rfind("Eigen/", 0) == 0 || header.find('.') == std::string::npos;
}

struct Include {
  std::string file;
  int line;
  std::string text;
  bool quoted;
};

std::vector<Include> includes_in(const fs::path& root, const std::string& folder) {
  static const std::regex include_line(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::vector<Include> found;
  for (const auto& entry : fs::directory_iterator(root / folder)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cpp") continue;
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      std::smatch m;
      if (std::regex_search(line, m, include_line)) {
        found.push_back({folder + "/" + entry.path().filename().string(), n, m[2], m[1] == "\""});
      }
    }
  }
  return found;
}

}  // namespace

TEST_CASE("every source file includes only what its layer may see") {
  const fs::path root = WALK_SOURCE_DIR;
  int checked = 0;
  for (const Rule& rule : kRules) {
    const auto includes = includes_in(root, rule.folder);
    CHECK(!includes.empty());
    for (const Include& inc : includes) {
      ++checked;
      INFO(inc.file << ":" << inc.line << ": #include " << inc.text);
      if (inc.quoted) {
        CHECK(inc.text.find("..") == std::string::npos);  // no way around the rules
        const std::string folder = folder_of(inc.text);
        const bool allowed =
            std::find(rule.may_quote.begin(), rule.may_quote.end(), folder) != rule.may_quote.end();
        CHECK(allowed);
        CHECK(fs::exists(root / inc.text));  // a path from the root, as every include is
      } else if (!rule.system_libraries) {
        CHECK(standard_or_eigen(inc.text));
      }
    }
  }
  CHECK(checked > 300);
}

TEST_CASE("the rules cover every source folder") {
  const fs::path root = WALK_SOURCE_DIR;
  std::set<std::string> ruled;
  for (const Rule& rule : kRules) ruled.insert(rule.folder);
  for (const char* top : {"solver", "raytrace", "preview"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".h" && ext != ".cpp") continue;
      const std::string folder = fs::relative(entry.path().parent_path(), root).string();
      if (folder == "solver/bench") continue;  // the benchmark links what it measures
      INFO(fs::relative(entry.path(), root).string());
      CHECK(ruled.count(folder) == 1);
    }
  }
}

// ctest runs each case by passing its name to the test binary, so a name that starts with
// '-' is read as an option ("Unrecognised token: --video") and the case fails without running.
TEST_CASE("no test case name starts with a dash") {
  const fs::path root = WALK_SOURCE_DIR;
  const std::regex name(R"re(TEST_CASE\(\s*"([^"]*))re");
  int cases = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root / "tests")) {
    if (entry.path().extension() != ".cpp") continue;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), name);
         it != std::sregex_iterator(); ++it) {
      const std::string found = (*it)[1].str();
      INFO(fs::relative(entry.path(), root).string() << ": \"" << found << "\"");
      CHECK((found.empty() || found[0] != '-'));
      ++cases;
    }
  }
  CHECK(cases > 300);
}
