#include "preview/gl/png_writer.h"

#include <filesystem>

#include "solver/io/image_file.h"

namespace preview {

void write_png_atomically(const std::string& path, int width, int height,
                          const std::vector<std::uint8_t>& rgb) {
  walk::write_checked_png(path, width, height, rgb)->commit();
}

std::string next_screenshot_path(const std::string& folder, const std::string& stem) {
  std::filesystem::create_directories(folder);
  std::string path = folder + "/" + stem + ".png";
  for (int n = 2; std::filesystem::exists(path); ++n) {
    path = folder + "/" + stem + "-" + std::to_string(n) + ".png";
  }
  return path;
}

}  // namespace preview
