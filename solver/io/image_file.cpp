#include "solver/io/image_file.h"

#include <spng.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>

#include "solver/base/input_error.h"

namespace walk {

namespace fs = std::filesystem;

std::string disk_full_error(const std::string& target, std::uint64_t bytes) {
  return "no space left writing " + target + " (" + std::to_string(bytes) + " bytes)";
}

bool is_disk_full(const InputError& e) {
  return std::string(e.what()).find(std::strerror(ENOSPC)) != std::string::npos;
}

void write_or_say_disk_full(AtomicFile& file, std::string_view bytes) {
  try {
    file.write(bytes);
  } catch (const InputError& e) {
    if (!is_disk_full(e)) throw;
    throw InputError(disk_full_error(file.target(), bytes.size()));
  }
}

std::unique_ptr<AtomicFile> write_checked_with(
    const std::string& path, const std::function<void(AtomicFile& file)>& fill,
    const std::function<std::string(const std::string& written)>& read_back, Naming naming) {
  auto file = std::make_unique<AtomicFile>(path, naming);
  fill(*file);
  std::error_code ec;
  std::string error = fs::file_size(file->path(), ec) == 0 || ec ? "the image writer wrote nothing"
                                                                 : read_back(file->path());
  if (!error.empty()) throw InputError("cannot write " + path + ": " + error);
  return file;
}

std::unique_ptr<AtomicFile> write_checked(
    const std::string& path, std::string_view bytes,
    const std::function<std::string(const std::string& written)>& read_back, Naming naming) {
  return write_checked_with(
      path, [&](AtomicFile& file) { write_or_say_disk_full(file, bytes); }, read_back, naming);
}

namespace {

// One libspng context, freed however the caller leaves.
struct SpngContext {
  explicit SpngContext(int flags) : ctx(spng_ctx_new(flags)) {
    if (!ctx) throw std::bad_alloc();
  }
  ~SpngContext() { spng_ctx_free(ctx); }
  SpngContext(const SpngContext&) = delete;
  SpngContext& operator=(const SpngContext&) = delete;
  spng_ctx* ctx;
};

// The largest image decoded: walk-render's largest (16384 x 16384), whose RGBA is 1 GiB.
constexpr std::uint64_t kMaxDecodedPixels = std::uint64_t(16384) * 16384;
// Deflate shrinks data at most some 1032 to 1: a file whose pixels need more bytes than
// that is refused before anything is allocated for them.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

// Samples a pixel of PNG colour type `colour` (a palette index is one).
int samples_of(std::uint8_t colour) {
  switch (colour) {
    case SPNG_COLOR_TYPE_TRUECOLOR:
      return 3;
    case SPNG_COLOR_TYPE_GRAYSCALE_ALPHA:
      return 2;
    case SPNG_COLOR_TYPE_TRUECOLOR_ALPHA:
      return 4;
    default:
      return 1;
  }
}

// Why a header's pixels cannot be decoded from `file_size` bytes, or "" when they can.
std::string size_refusal(const spng_ihdr& ihdr, std::size_t file_size) {
  const std::string size = std::to_string(ihdr.width) + "x" + std::to_string(ihdr.height);
  if (std::uint64_t(ihdr.width) * ihdr.height > kMaxDecodedPixels) {
    return size + " pixels, more than " + std::to_string(kMaxDecodedPixels) + " (16384x16384)";
  }
  // Each row: its filter byte, then its samples packed (interlacing adds a little).
  const std::uint64_t row_bits =
      std::uint64_t(ihdr.width) * samples_of(ihdr.color_type) * ihdr.bit_depth;
  const std::uint64_t filtered = (row_bits + 7) / 8 * ihdr.height + ihdr.height;
  if (filtered > kMaxDeflateRatio * file_size) {
    return size + " pixels cannot fit in its " + std::to_string(file_size) + " bytes";
  }
  return "";
}

// The last chunk of every PNG, whole: no data, so always the same CRC.
constexpr std::string_view kIend("\0\0\0\0IEND\xae\x42\x60\x82", 12);

// A decoding step's error as one line.
std::string spng_error(int status) {
  return status == SPNG_EOF || status == SPNG_IO_EOF ? std::string("cut short")
                                                     : std::string(spng_strerror(status));
}

}  // namespace

std::string encode_png(int width, int height, const std::vector<uint8_t>& rgb,
                       const PngText& text) {
  SpngContext encoder(SPNG_CTX_ENCODER);
  spng_set_option(encoder.ctx, SPNG_ENCODE_TO_BUFFER, 1);
  spng_ihdr ihdr{};
  ihdr.width = static_cast<std::uint32_t>(width);
  ihdr.height = static_cast<std::uint32_t>(height);
  ihdr.bit_depth = 8;
  ihdr.color_type = SPNG_COLOR_TYPE_TRUECOLOR;
  int status = spng_set_ihdr(encoder.ctx, &ihdr);
  // libspng holds the texts' pointers until it encodes; the keywords it copies.
  std::vector<std::string> values;
  std::vector<spng_text> chunks;
  values.reserve(text.size());
  for (const auto& [key, value] : text) {
    spng_text chunk{};
    if (key.size() >= sizeof chunk.keyword) {
      throw InputError("the PNG keyword '" + key + "' is longer than 79 characters");
    }
    std::memcpy(chunk.keyword, key.data(), key.size());
    chunk.type = SPNG_TEXT;
    values.push_back(value);
    chunk.text = values.back().data();
    chunk.length = value.size();
    chunks.push_back(chunk);
  }
  if (status == 0 && !chunks.empty()) {
    status = spng_set_text(encoder.ctx, chunks.data(), static_cast<std::uint32_t>(chunks.size()));
  }
  if (status == 0) {
    status =
        spng_encode_image(encoder.ctx, rgb.data(), rgb.size(), SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE);
  }
  if (status != 0) throw InputError("the PNG encoder refused it: " + spng_error(status));
  std::size_t size = 0;
  void* bytes = spng_get_png_buffer(encoder.ctx, &size, &status);
  if (!bytes) throw InputError("the PNG encoder refused it: " + spng_error(status));
  std::string out(static_cast<const char*>(bytes), size);
  std::free(bytes);  // the buffer is the caller's, from libspng's malloc
  return out;
}

std::optional<PngImage> decode_png(std::string_view bytes, std::string* why, bool pixels) {
  std::string ignored;
  std::string& reason = why ? *why : ignored;
  SpngContext decoder(0);
  // Every chunk's CRC is checked: a damaged text chunk is a damaged file, not one to skip.
  spng_set_crc_action(decoder.ctx, SPNG_CRC_ERROR, SPNG_CRC_ERROR);
  // Text chunks (zTXt and iTXt inflate) held to a few MB: our files' text is a few kB.
  spng_set_chunk_limits(decoder.ctx, bytes.size(), std::size_t(4) << 20);
  spng_set_png_buffer(decoder.ctx, bytes.data(), bytes.size());
  PngImage image;
  spng_ihdr ihdr{};
  // The header, then every chunk up to the pixels (libspng checks a CRC when it reads on).
  int status = spng_get_ihdr(decoder.ctx, &ihdr);
  if (status == 0) status = spng_decode_chunks(decoder.ctx);
  if (status != 0) {
    reason = spng_error(status);
    return std::nullopt;
  }
  image.width = static_cast<int>(ihdr.width);
  image.height = static_cast<int>(ihdr.height);
  if (pixels) {
    reason = size_refusal(ihdr, bytes.size());
    if (!reason.empty()) return std::nullopt;
    spng_trns transparency{};
    const bool alpha = ihdr.color_type == SPNG_COLOR_TYPE_GRAYSCALE_ALPHA ||
                       ihdr.color_type == SPNG_COLOR_TYPE_TRUECOLOR_ALPHA ||
                       spng_get_trns(decoder.ctx, &transparency) == 0;
    const int format = alpha ? SPNG_FMT_RGBA8 : SPNG_FMT_RGB8;
    image.channels = alpha ? 4 : 3;
    std::size_t size = 0;
    status = spng_decoded_image_size(decoder.ctx, format, &size);
    if (status == 0) {
      image.pixels.resize(size);
      status = spng_decode_image(decoder.ctx, image.pixels.data(), size, format,
                                 alpha ? SPNG_DECODE_TRNS : 0);
    }
    // The chunks after the pixels, up to IEND: a file cut there is not whole either.
    if (status == 0) status = spng_decode_chunks(decoder.ctx);
    if (status != 0) {
      reason = spng_error(status);
      return std::nullopt;
    }
    // libspng stops at IEND's type; its CRC (always the same, its data being empty) is
    // what shows the file was not cut in its last bytes.
    if (bytes.rfind(kIend) == std::string_view::npos) {
      reason = "cut short";
      return std::nullopt;
    }
  }
  std::uint32_t count = 0;
  status = spng_get_text(decoder.ctx, nullptr, &count);
  if (status == 0 && count > 0) {
    std::vector<spng_text> chunks(count);
    status = spng_get_text(decoder.ctx, chunks.data(), &count);
    for (std::uint32_t i = 0; status == 0 && i < count; ++i) {
      image.text[chunks[i].keyword] = std::string(chunks[i].text, chunks[i].length);
    }
  }
  if (status != 0 && status != SPNG_ECHUNKAVAIL) {  // no text is no error
    reason = spng_error(status);
    return std::nullopt;
  }
  reason.clear();
  return image;
}

std::unique_ptr<AtomicFile> write_checked_png(const std::string& path, int width, int height,
                                              const std::vector<uint8_t>& rgb, const PngText& text,
                                              Naming naming) {
  return write_checked(
      path, encode_png(width, height, rgb, text),
      [&](const std::string& written) {
        std::ifstream in(written, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
        const std::optional<PngImage> back = decode_png(bytes);
        if (!back) return std::string("the written file does not read back");
        if (back->width != width || back->height != height || back->channels != 3) {
          return std::string("the written file reads back as a different image");
        }
        if (back->pixels != rgb)
          return std::string("the written file reads back with other pixels");
        if (back->text != text) return std::string("the written file reads back with other text");
        return std::string();
      },
      naming);
}

}  // namespace walk
