// How a test process says it skipped something: a flag that tool_check.h sets and the
// shared main (catch_main.cpp) turns into the exit status ctest reads as "Skipped".
#pragma once

namespace walk::testing {

// The exit status of a test run that passed but skipped something for a missing tool
// (77, automake's "skipped"; a run that failed keeps a failure's status).
constexpr int kSkippedExit = 77;

// Whether this run skipped a test, or part of one, for a missing tool: the one flag of the
// test process, read by catch_main.cpp once the run is over.
inline bool& skipped_for_missing_tool() {
  static bool skipped = false;
  return skipped;
}

}  // namespace walk::testing
