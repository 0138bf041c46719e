// Writing images: OpenEXR (linear 32-bit float, with
// albedo, normal and depth layers; OpenEXR's library, in a module loaded for an EXR) and PNG
// (tone-mapped sRGB, dithered). Both carry the render's parameters as metadata. Both are written
// through an AtomicFile and read back before they replace anything, so a crash, Ctrl-C or a full
// disk never leaves a half-written file; a symlink stays a link, a device a device.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "raytrace/image.h"
#include "raytrace/tonemap.h"

namespace walk {
class AtomicFile;
}

namespace walk::rt {

// "walk:seed" → "7", … written into every file (PNG text chunks, EXR header attributes).
using Metadata = std::map<std::string, std::string>;

enum class ImageFormat { Png, Exr };
// By the file's extension: .png or .exr; throws InputError for anything else.
ImageFormat format_of(const std::string& path);

// Files written and checked under temporary names, then put in place together by
// commit(): a run that fails on one of its outputs (the EXR of --format both, the image
// beside --dump-scene) leaves none of them, and the old files untouched. Destroying an
// uncommitted batch removes its temporaries. Each add_* throws InputError naming the path.
class OutputBatch {
 public:
  OutputBatch();
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;

  void add_image(const std::string& path, const Image& image, const ToneSettings& tone,
                 const Metadata& metadata);
  void add_srgb8(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb,
                 const Metadata& metadata);
  void add_text(const std::string& path, std::string_view text);
  void commit();

 private:
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

// One image through a batch of one. Throws InputError naming the path when it cannot be
// written.
void write_image(const std::string& path, const Image& image, const ToneSettings& tone,
                 const Metadata& metadata);
void write_srgb8(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb,
                 const Metadata& metadata);

// The metadata of an existing image, or nothing when it cannot be read (--resume uses it
// to tell a finished frame from a partial one).
std::optional<Metadata> read_metadata(const std::string& path);

// Whether every pixel of the image at `path` reads back (a file cut short by a full disk,
// a killed copy or `truncate` has a whole header and metadata but not its pixels).
bool reads_whole(const std::string& path);

// Loads an 8-bit sRGB image (for contact sheets and tests).
std::optional<std::vector<uint8_t>> read_srgb8(const std::string& path, int* width, int* height);

}  // namespace walk::rt
