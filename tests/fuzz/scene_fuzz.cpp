// libFuzzer harness: the scene reader of walk-render --scene (walk::rt::scene_from_json) on any
// bytes. Seeds: a walk-render still --dump-scene file (scripts/fuzz.sh writes it).
#include <cstddef>
#include <cstdint>

#include "tests/fuzz/readers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  walk::fuzz::feed_scene({reinterpret_cast<const char*>(data), size});
  return 0;
}
