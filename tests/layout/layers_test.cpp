// The layering of docs/design.md, checked two ways: by the build (a model file that includes
// an I/O header does not compile, since walk_model publishes only its own folder; see the
// layer_probe tests in tests/CMakeLists.txt) and here, over every source file, by reading
// each #include against the folder rules: the folders whose headers it may include, and
// the system libraries (by their headers' prefixes) it may use.
#include <algorithm>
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

// A system library, by the prefixes of the header names its includes are written with
// (`#include FT_FREETYPE_H` is FreeType's macro, read as the name it is written with).
struct Library {
  std::string name;
  std::vector<std::string> prefixes;
};

const Library kEigen{"Eigen", {"Eigen/"}};
const Library kPosix{"POSIX", {"unistd.h", "fcntl.h", "spawn.h", "dlfcn.h", "sys/"}};
const Library kFmt{"fmt", {"fmt/"}};
const Library kJson{"nlohmann-json", {"nlohmann/"}};
const Library kCairoRsvg{"cairo/librsvg", {"cairo.h", "librsvg/"}};
const Library kSpng{"libspng", {"spng.h"}};
const Library kToml{"toml++", {"toml++/"}};
const Library kCli11{"CLI11", {"CLI/"}};
const Library kGlm{"GLM", {"glm/"}};
const Library kTbb{"TBB", {"tbb/"}};
const Library kEmbree{"Embree", {"embree3/"}};
const Library kOpenExr{"OpenEXR", {"OpenEXR/", "Imath/"}};
const Library kFreeType{"FreeType", {"ft2build.h", "FT_"}};
const Library kOpenGl{"OpenGL/GLU/freeglut", {"GL/"}};
const Library kX11{"X11", {"X11/"}};

struct Rule {
  std::string folder;                  // a source folder (its files, not its subfolders)
  std::vector<std::string> may_quote;  // folders whose headers it may include ("x/y.h")
  std::vector<Library> may_use;        // system libraries beyond the standard library
};

// Lowest layer first, as docs/design.md's layer table ("may use") has them. A folder may
// include its own headers and those of the folders listed, the standard library's, and
// the libraries listed: a layer uses a library below it only through that layer.
const std::vector<Rule> kRules = {
    {"solver/base", {"solver/base"}, {kFmt}},
    {"solver/model", {"solver/base", "solver/model"}, {kEigen}},
    {"solver/io",
     {"solver/base", "solver/model", "solver/io"},
     {kPosix, kFmt, kJson, kCairoRsvg, kSpng}},
    {"solver/course",
     {"solver/base", "solver/model", "solver/io", "solver/course"},
     {kPosix, kFmt, kToml}},
    {"solver/cli",
     {"solver/base", "solver/model", "solver/io", "solver/course", "solver/cli"},
     {kPosix, kCli11}},
    {"raytrace", {"raytrace"}, {kPosix, kGlm, kTbb, kEmbree}},
    {"raytrace/app",
     {"solver/base", "solver/model", "solver/io", "solver/course", "solver/cli", "raytrace",
      "raytrace/app"},
     {kPosix, kGlm, kTbb, kCli11, kJson, kOpenExr, kFreeType}},
    // The class view's logic, testable without a display: no GL, no GLUT, no X, no files
    // of its own (lessons come from solver/course, processes from solver/io).
    {"preview",
     {"solver/base", "solver/model", "solver/io", "solver/course", "solver/cli", "preview"},
     {kGlm, kFmt, kCli11}},
    {"preview/gl",
     {"solver/base", "solver/model", "solver/io", "solver/course", "solver/cli", "preview",
      "preview/gl"},
     {kPosix, kEigen, kGlm, kOpenGl, kX11, kFreeType}},
};

// Includes that break the rules today and are being moved (issue 25); each must still be
// there (a stale entry fails too, so it goes with the include it excused).
struct KnownException {
  std::string file, header, why;
};
const std::vector<KnownException> kKnownExceptions = {
    // none: the last two (GLUT in preview/keys.cpp, toml++ in preview/lesson_panel.cpp)
    // went with issue 25
};

std::string folder_of(const std::string& include) {
  const auto slash = include.rfind('/');
  return slash == std::string::npos ? "" : include.substr(0, slash);
}

// The standard library's headers have neither an extension nor a folder.
bool standard_header(const std::string& header) {
  return header.find_first_of("./") == std::string::npos && header.rfind("FT_", 0) != 0;
}

// The library of `rule`'s list that `header` belongs to, or nothing.
const Library* library_of(const Rule& rule, const std::string& header) {
  for (const Library& library : rule.may_use) {
    for (const std::string& prefix : library.prefixes) {
      if (header.rfind(prefix, 0) == 0) return &library;
    }
  }
  return nullptr;
}

bool system_header_allowed(const Rule& rule, const std::string& header) {
  return standard_header(header) || library_of(rule, header) != nullptr;
}

const Rule& rule_for(const std::string& folder) {
  for (const Rule& rule : kRules) {
    if (rule.folder == folder) return rule;
  }
  FAIL("no rule for " << folder);
  return kRules.front();
}

struct Include {
  std::string file;
  int line;
  std::string text;
  bool quoted;
};

std::vector<Include> includes_in(const fs::path& root, const std::string& folder) {
  // <x>, "x", or a macro that names the header (FreeType's FT_FREETYPE_H).
  static const std::regex include_line(R"(^\s*#\s*include\s*(?:([<"])([^>"]+)[>"]|([A-Z_0-9]+)))");
  std::vector<Include> found;
  for (const auto& entry : fs::directory_iterator(root / folder)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cpp") continue;
    std::ifstream in(entry.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      std::smatch m;
      if (std::regex_search(line, m, include_line)) {
        const bool quoted = m[1] == "\"";
        found.push_back({folder + "/" + entry.path().filename().string(), n,
                         m[2].matched ? m[2].str() : m[3].str(), quoted});
      }
    }
  }
  return found;
}

bool known_exception(const Include& inc) {
  return std::any_of(
      kKnownExceptions.begin(), kKnownExceptions.end(),
      [&](const KnownException& e) { return e.file == inc.file && e.header == inc.text; });
}

}  // namespace

TEST_CASE("every source file includes only what its layer may see") {
  const fs::path root = WALK_SOURCE_DIR;
  int checked = 0;
  std::set<std::string> excused;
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
      } else if (known_exception(inc)) {
        excused.insert(inc.file + " " + inc.text);
      } else {
        INFO("a system library " << rule.folder << "/ may not use (docs/design.md's table)");
        CHECK(system_header_allowed(rule, inc.text));
      }
    }
  }
  CHECK(checked > 300);
  for (const KnownException& e : kKnownExceptions) {
    INFO("a known exception no include needs any more: " << e.file << " <" << e.header << "> ("
                                                         << e.why << ")");
    CHECK(excused.count(e.file + " " + e.header) == 1);
  }
}

// The rules can refuse: the includes the issue found in the wrong layer, and one a layer
// would use only through the layer below it.
TEST_CASE("the layer rules refuse a system library a folder may not use") {
  CHECK_FALSE(system_header_allowed(rule_for("preview"), "GL/freeglut.h"));
  CHECK_FALSE(system_header_allowed(rule_for("preview"), "GL/gl.h"));
  CHECK_FALSE(system_header_allowed(rule_for("preview"), "toml++/toml.h"));
  CHECK_FALSE(system_header_allowed(rule_for("preview"), "unistd.h"));
  CHECK_FALSE(system_header_allowed(rule_for("solver/model"), "fmt/format.h"));
  CHECK_FALSE(system_header_allowed(rule_for("solver/model"), "unistd.h"));
  CHECK_FALSE(system_header_allowed(rule_for("solver/model"), "nlohmann/json.hpp"));
  CHECK_FALSE(system_header_allowed(rule_for("solver/io"), "toml++/toml.h"));
  CHECK_FALSE(system_header_allowed(rule_for("raytrace"), "Eigen/Core"));
  CHECK_FALSE(system_header_allowed(rule_for("raytrace"), "CLI/CLI.hpp"));
  CHECK_FALSE(system_header_allowed(rule_for("preview"), "FT_FREETYPE_H"));
  // And let through what the table allows.
  CHECK(system_header_allowed(rule_for("solver/model"), "Eigen/Core"));
  CHECK(system_header_allowed(rule_for("solver/model"), "vector"));
  CHECK(system_header_allowed(rule_for("preview/gl"), "GL/freeglut.h"));
  CHECK(system_header_allowed(rule_for("preview/gl"), "FT_FREETYPE_H"));
  CHECK(system_header_allowed(rule_for("preview"), "glm/glm.hpp"));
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
// '-' is read as an option ("Unrecognised token: --video") and the case fails without running,
// and a ';' is CMake's list separator: the name is cut there, matches no case, and 18 cases
// passed that way without running until 2026-12-25 (tests/CMakeLists.txt's --warn NoTests
// now fails such a run too).
TEST_CASE("no test case name starts with a dash or holds a semicolon") {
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
      CHECK(found.find(';') == std::string::npos);
      ++cases;
    }
  }
  CHECK(cases > 300);
}
