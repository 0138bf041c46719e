#include "preview/gl/png_writer.h"

#include <OpenImageIO/imageio.h>

#include <cstring>
#include <filesystem>

#include "solver/io/atomic_file.h"
#include "solver/model/input_error.h"

namespace preview {

namespace {

// Why the PNG at `path` is not `rgb`, or "" when it is: OIIO's PNG writer reports no
// failed write (a full disk gives a short file and success), so it is read back first.
std::string read_back_error(const std::string& path, int width, int height,
                            const std::vector<std::uint8_t>& rgb) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return "the written file does not read back: " + OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.width != width || spec.height != height || spec.nchannels != 3) {
    return "the written file reads back as a different image";
  }
  std::vector<std::uint8_t> back(rgb.size());
  const bool read = in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, back.data());
  std::string error = read ? "" : "the written file does not read back: " + in->geterror();
  in->close();
  if (read && back != rgb) error = "the written file reads back with other pixels";
  return error;
}

}  // namespace

void write_png_atomically(const std::string& path, int width, int height,
                          const std::vector<std::uint8_t>& rgb) {
  walk::AtomicFile file(path);
  auto output = OIIO::ImageOutput::create("png");
  const OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  bool ok = output && output->open(file.path(), spec) &&
            output->write_image(OIIO::TypeDesc::UINT8, rgb.data());
  std::string reason = output ? output->geterror() : OIIO::geterror();
  if (output) ok = output->close() && ok;
  if (ok) reason = read_back_error(file.path(), width, height, rgb);
  if (!ok || !reason.empty()) {
    throw walk::InputError("cannot write '" + path + "'" + (reason.empty() ? "" : ": " + reason));
  }
  file.commit();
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
