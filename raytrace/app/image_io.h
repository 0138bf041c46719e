// Writing images: OpenEXR (linear 32-bit float, with
// albedo, normal and depth layers; OpenEXR's library, in a module loaded for an EXR) and PNG
// (tone-mapped sRGB, dithered; libspng). Both carry the render's parameters as metadata. Both
// are written through an AtomicFile and read back before they replace anything, so a crash,
// Ctrl-C or a full disk never leaves a half-written file; a symlink stays a link, a device a
// device. Each format is one ImageCodec row: a new one is a row here and its encoder.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "raytrace/image.h"
#include "raytrace/tonemap.h"
#include "solver/io/atomic_file.h"

namespace walk::rt {

// "walk:seed" → "7", … written into every file (PNG text chunks, EXR header attributes).
using Metadata = std::map<std::string, std::string>;

// One image format walk-render writes: --format's name for it, its extension, how an image
// becomes its file and how a file reads back (the check after writing, and --resume's).
// --format's names, the files of --format both, -o's extension check, the temporaries a
// killed run leaves and the memory estimate all read image_codecs().
struct ImageCodec {
  std::string_view name;       // --format's: "png"
  std::string_view extension;  // lower case, with the dot: ".png"
  // Whether the file holds the linear image and its layers (EXR), not the picture as shown
  // (tone-mapped 8-bit sRGB, which a plate's captions are drawn on).
  bool linear;
  double library_bytes;  // what its library holds while it writes (Run's memory estimate)
  // The file of `image` (or of 8-bit sRGB pixels, top row first) at `path`, written under a
  // temporary name and read back, not yet in place. Throws InputError naming the path.
  // `naming` says who chose the path (solver/io/atomic_file.h).
  std::unique_ptr<AtomicFile> (*write_image)(const std::string& path, const Image& image,
                                             const ToneSettings& tone, const Metadata& metadata,
                                             Naming naming);
  std::unique_ptr<AtomicFile> (*write_srgb8)(const std::string& path, int width, int height,
                                             const std::vector<uint8_t>& rgb,
                                             const Metadata& metadata, Naming naming);
  // The file's metadata, or nothing when it cannot be read.
  std::optional<Metadata> (*read_metadata)(const std::string& path);
  // Whether every pixel of the file reads back.
  bool (*reads_whole)(const std::string& path);
  // Its pixels as 8-bit sRGB (channels 0–2; alpha dropped), or nothing.
  std::optional<std::vector<uint8_t>> (*read_srgb8)(const std::string& path, int* width,
                                                    int* height);
};

// Every format, in the order --format lists them and --format both writes them.
std::span<const ImageCodec> image_codecs();
// --format's value for every codec at once.
inline constexpr std::string_view kEveryFormat = "both";
// --format's names: each codec's, then kEveryFormat.
std::vector<std::string> image_format_names();
// The codec of --format `name`, or null (kEveryFormat is none).
const ImageCodec* codec_named(std::string_view name);
// The codec for the file's extension (any case), or null.
const ImageCodec* find_codec_of(const std::string& path);
// The same; throws InputError for an extension no codec has ("-o PATH: unknown image type
// '.EXT' (allowed: .png, .exr)").
const ImageCodec& codec_of(const std::string& path);
// The codecs --format `format` writes: its own, or every one for kEveryFormat.
std::vector<const ImageCodec*> codecs_of_format(std::string_view format);
// A one-image driver's files: `path`, then with --format both `path` with every other
// codec's extension.
std::vector<std::string> image_paths(const std::string& path, std::string_view format);

// Files written and checked under temporary names, then put in place together by
// commit(): a run that fails on one of its outputs (the EXR of --format both, the image
// beside --dump-scene) leaves none of them, and the old files untouched. Destroying an
// uncommitted batch removes its temporaries. Each add_* throws InputError naming the path;
// a path of Naming::Program's that is not a regular file or a free name is refused.
class OutputBatch {
 public:
  OutputBatch();
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;

  void add_image(const std::string& path, const Image& image, const ToneSettings& tone,
                 const Metadata& metadata, Naming naming = Naming::User);
  void add_srgb8(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb,
                 const Metadata& metadata, Naming naming = Naming::User);
  void add_text(const std::string& path, std::string_view text, Naming naming = Naming::User);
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

// The metadata of an existing image, or nothing when it cannot be read or its extension is
// no codec's (--resume uses it to tell a finished frame from a partial one).
std::optional<Metadata> read_metadata(const std::string& path);

// Whether every pixel of the image at `path` reads back (a file cut short by a full disk,
// a killed copy or `truncate` has a whole header and metadata but not its pixels).
bool reads_whole(const std::string& path);

// Loads an 8-bit sRGB image (for contact sheets and tests); nothing for an unknown extension.
std::optional<std::vector<uint8_t>> read_srgb8(const std::string& path, int* width, int* height);

}  // namespace walk::rt
