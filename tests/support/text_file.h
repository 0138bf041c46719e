// Reading a whole text file, and finding the course's lesson files, for the lesson tests.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace walk::testing {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every lessons/*.toml of the source tree, in name order.
inline std::vector<std::filesystem::path> lesson_files() {
  std::vector<std::filesystem::path> files;
  const auto folder = std::filesystem::path(WALK_SOURCE_DIR) / "lessons";
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace walk::testing
