// The entry points of walk_image_codec.so, the module that encodes and decodes EXR images
// with OpenEXR. PNG needs no module (solver/io/image_file.h encodes it with libspng), so
// walk-render does not link OpenEXR: image_io.cpp loads the module (LoadableModule) only
// when an EXR is written or read, and a PNG-only run never maps it. (The module wrote
// through OpenImageIO once, whose ~260 shared libraries took 0.35–0.4 s to load.) A C interface, so
// that the two sides share no C++ objects across the dlopen boundary; everything else about image
// files (atomic writes, read-back checks, the EXR's layers) stays in image_io.cpp.
#pragma once

#include <cstddef>
#include <cstdint>

namespace walk::rt {

inline constexpr const char* kImageCodecModule = "walk_image_codec.so";
inline constexpr const char* kImageEncodeEntryPoint = "walk_image_encode";
inline constexpr const char* kImageReadEntryPoint = "walk_image_read";

}  // namespace walk::rt

extern "C" {

// An image to encode as a ZIP-compressed EXR: `channels` interleaved values a pixel, 8-bit
// unsigned or 32-bit float.
struct WalkImageLayout {
  int width, height, channels;
  int is_float;                      // 0: uint8, 1: float
  const char* const* channel_names;  // `channels` names, or null for R, G, B, A
  const char* const* attributes;     // key, value, key, value, … (strings)
  int attribute_count;               // pairs
};

// Receives the encoded bytes a piece at a time, each to be put at `offset` in the file: the
// pieces come mostly in order, but OpenEXR goes back to fill in its table of line-block
// offsets when it closes the file. So the caller can write the file as it is encoded,
// without holding it in memory. Returns 0, or non-zero to stop the encoder (the caller
// keeps its own reason).
typedef int (*WalkByteSink)(void* sink, const unsigned char* data, std::size_t size,
                            std::uint64_t offset);

// Encodes `pixels` (`file_name` is what the writer is told it writes) and hands the file's
// bytes to `sink`. Returns 0, or non-zero with a one-line reason in `error` (also when
// the sink refused a piece).
typedef int (*WalkImageEncode)(const WalkImageLayout* layout, const void* pixels,
                               const char* file_name, WalkByteSink sink, void* sink_context,
                               char* error, std::size_t error_size);

// What a read tells its caller, in order: the header, each string attribute, then the
// pixels into the buffer the header callback returned (none when it returns null).
struct WalkImageReader {
  void* context;
  void* (*header)(void* context, int width, int height, int channels,
                  const char* const* channel_names);
  void (*attribute)(void* context, const char* key, const char* value);
};

enum WalkImageReadStatus { kWalkImageRead = 0, kWalkImageUnopenable = 1, kWalkImageShort = 2 };

// Reads the image at `path`: `channels` channels from the first (-1: all the file has), as
// uint8 or float. Returns a WalkImageReadStatus; on failure a one-line reason in `error`.
typedef int (*WalkImageRead)(const char* path, int channels, int is_float,
                             const WalkImageReader* reader, char* error, std::size_t error_size);

int walk_image_encode(const WalkImageLayout* layout, const void* pixels, const char* file_name,
                      WalkByteSink sink, void* sink_context, char* error, std::size_t error_size);
int walk_image_read(const char* path, int channels, int is_float, const WalkImageReader* reader,
                    char* error, std::size_t error_size);
}
