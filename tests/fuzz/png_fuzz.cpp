// libFuzzer harness: the PNG reader (walk::decode_png, libspng behind it) on any bytes, as
// walk-render --resume meets the files left in its folder. Seeds: tests/fuzz/seeds/png/
// (other kinds: grey, 16-bit, alpha, palette, interlaced) and a still scripts/fuzz.sh renders.
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/readers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  walk::fuzz::feed_png({reinterpret_cast<const char*>(data), size});
  return 0;
}
