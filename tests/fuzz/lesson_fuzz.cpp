// libFuzzer harness: the lesson loader (walk::load_lesson) on any bytes. Seeds: lessons/*.toml.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "tests/fuzz/readers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // load_lesson reads only files. One scratch file per process: -jobs runs several at once.
  static const std::string scratch = (std::filesystem::temp_directory_path() /
                                      ("walk-lesson-fuzz-" + std::to_string(getpid()) + ".toml"))
                                         .string();
  walk::fuzz::feed_lesson({reinterpret_cast<const char*>(data), size}, scratch);
  return 0;
}
