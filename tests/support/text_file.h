// Reading a whole text file, for the lesson tests.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace walk::testing {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace walk::testing
