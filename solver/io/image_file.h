// The one image writer every image output goes through (walk-render's PNG and EXR,
// walk-preview's snapshot): the file's bytes written through an AtomicFile with every write
// checked (a full disk is "no space left writing TARGET (N bytes)"), then read back before
// it may replace anything; the caller commits it, alone or with the other outputs of its
// run. PNG is encoded and decoded by libspng (one small library over zlib, loaded in well
// under a millisecond) and read back pixel for pixel; walk-render's EXRs are encoded by
// OpenEXR in a module (raytrace/app/image_codec_module.h). OpenImageIO, which wrote both
// once, cost some 260 shared libraries to load, more than a small still takes to render.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "solver/base/input_error.h"
#include "solver/io/atomic_file.h"

namespace walk {

// A PNG's text chunks: keyword → text ("walk:seed" → "7"), each a tEXt chunk.
using PngText = std::map<std::string, std::string>;

// How a full disk is said, in one line: "no space left writing TARGET (N bytes)", N the
// whole file's size.
std::string disk_full_error(const std::string& target, std::uint64_t bytes);
// Whether `e` is AtomicFile's error for a full disk.
bool is_disk_full(const InputError& e);

// Appends `bytes` to `file`; a full disk is said as disk_full_error says it. Other
// failures are AtomicFile's InputError.
void write_or_say_disk_full(AtomicFile& file, std::string_view bytes);

// Has `fill` write an AtomicFile for `path` (an encoder streaming into it), then asks
// `read_back` (given the written file's name) why it is not the image meant, "" when it
// is. Returns the file written but not committed. Throws `fill`'s InputError, or
// "cannot write PATH: WHY". `naming` says who chose `path` (atomic_file.h).
std::unique_ptr<AtomicFile> write_checked_with(
    const std::string& path, const std::function<void(AtomicFile& file)>& fill,
    const std::function<std::string(const std::string& written)>& read_back,
    Naming naming = Naming::User);
// The same with `bytes` written whole (write_or_say_disk_full).
std::unique_ptr<AtomicFile> write_checked(
    const std::string& path, std::string_view bytes,
    const std::function<std::string(const std::string& written)>& read_back,
    Naming naming = Naming::User);

// 8-bit RGB (`rgb`, top row first) as a PNG: IHDR, one tEXt chunk per `text` entry in key
// order, IDAT, IEND. Keywords must be 1–79 Latin-1 characters without a leading, trailing
// or double space, each text non-empty and free of NUL; throws InputError saying why not.
std::string encode_png(int width, int height, const std::vector<std::uint8_t>& rgb,
                       const PngText& text = {});

// A PNG's pixels (8 bits a channel, whatever depth, palette or interlacing the file has)
// and text.
struct PngImage {
  int width = 0, height = 0, channels = 0;  // 3 RGB (grey repeated), 4 RGBA (the file has alpha)
  std::vector<std::uint8_t> pixels;         // channels interleaved, top row first
  PngText text;
};

// Decodes a PNG's bytes: every chunk's CRC checked (the text's too), every pixel
// inflated, up to IEND. On failure, nothing, and `why` (if given) one line saying why ("cut
// short", "invalid chunk checksum", "4000000000x1 pixels cannot fit in its 80 bytes", …).
// Without `pixels`, only the header and the text chunks before the first IDAT (where
// writers put them), read up to that IDAT: a file cut short in its pixels still says what
// made it (--resume reads that first).
std::optional<PngImage> decode_png(std::string_view bytes, std::string* why = nullptr,
                                   bool pixels = true);

// write_checked of encode_png's bytes, read back pixel for pixel (and its text).
std::unique_ptr<AtomicFile> write_checked_png(const std::string& path, int width, int height,
                                              const std::vector<std::uint8_t>& rgb,
                                              const PngText& text = {},
                                              Naming naming = Naming::User);

}  // namespace walk
