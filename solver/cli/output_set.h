// All the files one run writes, written all or none: each output's contents are made
// first, then every path is checked (its folder takes a new file, or it is a device or
// FIFO one may write), and only then are they written, each through
// write_file_atomically. A run that fails on any output leaves no output behind.
#pragma once

#include <string>
#include <vector>

namespace walk {

class OutputSet {
 public:
  void add(std::string path, std::string contents);

  // Throws InputError naming the first path that cannot be written (check_writable).
  void check_all() const;
  // check_all(), then every file. Should a write still fail (a full disk), the files this call
  // created are removed again before the InputError is passed on; a file it replaced keeps its new
  // contents.
  void write_all() const;

 private:
  struct Output {
    std::string path, contents;
  };
  std::vector<Output> outputs_;
};

// Throws InputError ("cannot write 'PATH': reason") unless a file can be written at `path`.
void check_writable(const std::string& path);

}  // namespace walk
