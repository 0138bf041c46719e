// The one Catch2 main of every test binary: Catch2's own, but a run that passed after
// skipping something for a missing tool exits kSkippedExit, so that ctest reports the case
// as skipped, naming it, instead of passing it in silence (tool_check.h).
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "tests/support/skip_status.h"

int main(int argc, char* argv[]) {
  const int failures = Catch::Session().run(argc, argv);
  if (failures == 0 && walk::testing::skipped_for_missing_tool()) {
    return walk::testing::kSkippedExit;
  }
  // Catch2 exits with the count of failed assertions: 77 of them must not read as a skip.
  return failures == walk::testing::kSkippedExit ? 1 : failures;
}
