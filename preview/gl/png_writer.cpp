#include "preview/gl/png_writer.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "solver/model/input_error.h"

namespace preview {

void write_png_atomically(const std::string& path, int width, int height,
                          const std::vector<std::uint8_t>& rgb) {
  const std::string temporary = path + ".tmp" + std::to_string(getpid());
  auto output = OIIO::ImageOutput::create("png");
  const OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  bool ok = output && output->open(temporary, spec) &&
            output->write_image(OIIO::TypeDesc::UINT8, rgb.data());
  std::string reason = output ? output->geterror() : OIIO::geterror();
  if (output) ok = output->close() && ok;
  if (ok && std::rename(temporary.c_str(), path.c_str()) != 0) {
    ok = false;
    reason = "cannot rename the temporary file into place";
  }
  if (!ok) {
    std::remove(temporary.c_str());
    throw walk::InputError("cannot write '" + path + "'" + (reason.empty() ? "" : ": " + reason));
  }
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
