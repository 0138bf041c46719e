// libFuzzer harness: walk-solve's whole command line (parse_solve_options), one argument a
// line. Seeds: typical command lines (scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/readers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  walk::fuzz::feed_solve_args({reinterpret_cast<const char*>(data), size});
  return 0;
}
