// feed_png (readers.h), in its own library: the PNG harness needs only the image file
// reader, not the programs' option parsers, so a fuzz build of it compiles no renderer.
#include <optional>
#include <stdexcept>
#include <string>

#include "solver/io/image_file.h"
#include "tests/fuzz/readers.h"

namespace walk::fuzz {

bool feed_png(std::string_view bytes) {
  bool accepted = false;
  for (const bool pixels : {false, true}) {
    std::string why;
    const std::optional<PngImage> image = decode_png(bytes, &why, pixels);
    if (!image) {
      if (why.empty() || why.find('\n') != std::string::npos) {
        throw std::logic_error("a PNG refused without one line saying why: '" + why + "'");
      }
      continue;
    }
    if (image->width <= 0 || image->height <= 0) throw std::logic_error("a PNG of no pixels");
    if (pixels && image->pixels.size() !=
                      size_t(image->width) * size_t(image->height) * size_t(image->channels)) {
      throw std::logic_error("a PNG's pixels are not as many as its header says");
    }
    accepted = pixels;
  }
  return accepted;
}

}  // namespace walk::fuzz
