#include "solver/cli/output_set.h"

#include <filesystem>

#include "solver/io/atomic_file.h"

namespace walk {

// A would-be AtomicFile checks exactly what the write will need (the folder exists and
// takes a new file; a device or FIFO is writable) and leaves nothing behind.
void check_writable(const std::string& path) {
  const AtomicFile probe(path);
}

void OutputSet::add(std::string path, std::string contents) {
  outputs_.push_back({std::move(path), std::move(contents)});
}

void OutputSet::check_all() const {
  for (const Output& output : outputs_) check_writable(output.path);
}

void OutputSet::write_all() const {
  check_all();
  std::vector<std::string> created;
  try {
    for (const Output& output : outputs_) {
      const bool existed = std::filesystem::exists(output.path);
      write_file_atomically(output.path, output.contents);
      if (!existed) created.push_back(output.path);
    }
  } catch (...) {
    std::error_code ignored;
    for (const std::string& path : created) std::filesystem::remove(path, ignored);
    throw;
  }
}

}  // namespace walk
