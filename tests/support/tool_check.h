// The tools outside the build that some tests drive (ffmpeg, xvfb-run, oiiotool, ...): a
// test that needs one and does not find it says which is missing and returns, so a
// machine without it still runs the rest. CI installs every one of them, and there a
// missing tool is a broken set-up, not a reason to skip: under WALK_REQUIRE_TOOLS=1
// (scripts/test.sh sets it) the same check fails the test instead. A test that skipped and
// failed nothing exits kSkippedExit (catch_main.cpp), which ctest shows as "Skipped"
// (SKIP_RETURN_CODE, tests/CMakeLists.txt) rather than as passed.
#pragma once

#include <catch2/catch.hpp>
#include <cstdlib>
#include <initializer_list>
#include <string>

#include "tests/support/shell_run.h"
#include "tests/support/skip_status.h"

namespace walk::testing {

// Whether a missing tool fails the test (WALK_REQUIRE_TOOLS set and not "0").
inline bool tools_required() {
  const char* required = std::getenv("WALK_REQUIRE_TOOLS");
  return required != nullptr && std::string(required) != "" && std::string(required) != "0";
}

// Whether every one of `tools` is on PATH. When one is not: a warning naming each missing
// tool (and `package`, the Debian package that has it), or under WALK_REQUIRE_TOOLS a
// failure; then false, and the test returns: `if (!have_tools({"ffmpeg"}, "ffmpeg")) return;`.
inline bool have_tools(std::initializer_list<std::string> tools, const std::string& package = "") {
  std::string missing;
  for (const std::string& tool : tools) {
    if (!have_command(tool)) missing += (missing.empty() ? "" : ", ") + tool;
  }
  if (missing.empty()) return true;
  const std::string from = package.empty() ? "" : " (" + package + ")";
  if (tools_required()) {
    FAIL_CHECK("missing tool: " << missing << from
                                << " is not on PATH, and WALK_REQUIRE_TOOLS says every tool "
                                   "the tests use is installed");
  } else {
    WARN("skipped: missing tool: " << missing << from << " is not on PATH");
    skipped_for_missing_tool() = true;
  }
  return false;
}

}  // namespace walk::testing
