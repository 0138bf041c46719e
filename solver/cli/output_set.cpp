#include "solver/cli/output_set.h"

#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "solver/io/atomic_file.h"
#include "solver/model/input_error.h"

namespace walk {

namespace {
[[noreturn]] void cannot_write(const std::string& path, int error) {
  throw InputError("cannot write '" + path + "': " + std::strerror(error));
}
}  // namespace

void check_writable(const std::string& path) {
  struct stat target {};
  if (::stat(path.c_str(), &target) == 0) {
    if (S_ISDIR(target.st_mode)) cannot_write(path, EISDIR);
    if (!S_ISREG(target.st_mode)) {  // a device or FIFO is written into, not replaced
      if (::access(path.c_str(), W_OK) != 0) cannot_write(path, errno);
      return;
    }
  }
  // A regular file is replaced by a new one in its folder: try making one there.
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::string probe = (folder.empty() ? std::string(".") : folder.string()) + "/.walk-probe-XXXXXX";
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) cannot_write(path, errno);
  ::close(fd);
  ::unlink(probe.c_str());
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
