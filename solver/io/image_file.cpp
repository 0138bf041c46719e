#include "solver/io/image_file.h"

#include <zlib.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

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
    const std::function<std::string(const std::string& written)>& read_back) {
  auto file = std::make_unique<AtomicFile>(path);
  fill(*file);
  std::error_code ec;
  std::string error = fs::file_size(file->path(), ec) == 0 || ec ? "the image writer wrote nothing"
                                                                 : read_back(file->path());
  if (!error.empty()) throw InputError("cannot write " + path + ": " + error);
  return file;
}

std::unique_ptr<AtomicFile> write_checked(
    const std::string& path, std::string_view bytes,
    const std::function<std::string(const std::string& written)>& read_back) {
  return write_checked_with(
      path, [&](AtomicFile& file) { write_or_say_disk_full(file, bytes); }, read_back);
}

namespace {

constexpr std::array<unsigned char, 8> kSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

void put32(std::string& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out += static_cast<char>((v >> shift) & 0xFFu);
}

uint32_t get32(std::string_view bytes, size_t at) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data()) + at;
  return uint32_t(b[0]) << 24 | uint32_t(b[1]) << 16 | uint32_t(b[2]) << 8 | uint32_t(b[3]);
}

// A chunk: length, type, data, and the CRC-32 of type and data.
void put_chunk(std::string& out, const char* type, std::string_view data) {
  put32(out, static_cast<uint32_t>(data.size()));
  const size_t start = out.size();
  out.append(type, 4);
  out.append(data);
  const auto* typed = reinterpret_cast<const Bytef*>(out.data() + start);
  put32(out, static_cast<uint32_t>(crc32(0L, typed, static_cast<uInt>(4 + data.size()))));
}

// Paeth's predictor (PNG spec. 9.4): whichever of left, up, upper-left is nearest a + b − c.
int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
}

// The predictor of filter `type` for byte i of a row (`prior` is the row above, zeros for
// the first), `bpp` bytes a pixel, from the unfiltered bytes `row`.
int predict(int type, const uint8_t* row, const uint8_t* prior, size_t i, size_t bpp) {
  const int a = i >= bpp ? row[i - bpp] : 0, b = prior[i], c = i >= bpp ? prior[i - bpp] : 0;
  switch (type) {
    case 1:
      return a;
    case 2:
      return b;
    case 3:
      return (a + b) / 2;
    case 4:
      return paeth(a, b, c);
    default:
      return 0;
  }
}

}  // namespace

std::string encode_png(int width, int height, const std::vector<uint8_t>& rgb,
                       const PngText& text) {
  constexpr size_t kBpp = 3;
  const size_t stride = size_t(width) * kBpp;
  std::string raw;  // each row: its filter type, then the filtered bytes
  raw.reserve((stride + 1) * size_t(height));
  const std::vector<uint8_t> zeros(stride, 0);
  std::vector<uint8_t> best(stride), trial(stride);
  for (int y = 0; y < height; ++y) {
    const uint8_t* row = &rgb[size_t(y) * stride];
    const uint8_t* prior = y > 0 ? row - stride : zeros.data();
    // The filter whose output is smallest as signed bytes: the usual heuristic (libpng's).
    long best_cost = -1;
    int best_type = 0;
    for (int type = 0; type <= 4; ++type) {
      long cost = 0;
      for (size_t i = 0; i < stride; ++i) {
        trial[i] = static_cast<uint8_t>(row[i] - predict(type, row, prior, i, kBpp));
        cost += std::abs(static_cast<int8_t>(trial[i]));
      }
      if (best_cost < 0 || cost < best_cost) best_cost = cost, best_type = type, best.swap(trial);
    }
    raw += static_cast<char>(best_type);
    raw.append(reinterpret_cast<const char*>(best.data()), stride);
  }
  uLongf packed_size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(packed_size, '\0');
  compress2(reinterpret_cast<Bytef*>(packed.data()), &packed_size,
            reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()),
            Z_DEFAULT_COMPRESSION);
  packed.resize(packed_size);

  std::string out(reinterpret_cast<const char*>(kSignature.data()), kSignature.size());
  std::string header;
  put32(header, static_cast<uint32_t>(width));
  put32(header, static_cast<uint32_t>(height));
  header += std::string{8, 2, 0, 0, 0};  // 8 bits, RGB, deflate, adaptive filters, progressive
  put_chunk(out, "IHDR", header);
  for (const auto& [key, value] : text) put_chunk(out, "tEXt", key + '\0' + value);
  put_chunk(out, "IDAT", packed);
  put_chunk(out, "IEND", "");
  return out;
}

std::optional<PngImage> decode_png(std::string_view bytes, PngProblem* problem, bool pixels) {
  PngProblem ignored;
  PngProblem& why = problem ? *problem : ignored;
  why = PngProblem::Broken;
  if (bytes.size() < kSignature.size() ||
      std::memcmp(bytes.data(), kSignature.data(), kSignature.size()) != 0) {
    return std::nullopt;
  }
  PngImage image;
  int depth = 0, colour = -1, interlace = 0;
  std::string packed;
  bool ended = false;
  for (size_t at = kSignature.size(); at + 12 <= bytes.size();) {
    const size_t length = get32(bytes, at);
    // Without pixels, the header and the text before them are the answer: a file cut
    // short in its pixels still says what made it (--resume reads that first).
    if (!pixels && bytes.compare(at + 4, 4, "IDAT") == 0) {
      ended = true;
      break;
    }
    if (length > bytes.size() - at - 12) return std::nullopt;  // cut short inside it
    const std::string_view type = bytes.substr(at + 4, 4), data = bytes.substr(at + 8, length);
    const auto* typed = reinterpret_cast<const Bytef*>(bytes.data() + at + 4);
    if (crc32(0L, typed, static_cast<uInt>(length + 4)) != get32(bytes, at + 8 + length)) {
      return std::nullopt;
    }
    if (type == "IHDR" && length == 13) {
      image.width = static_cast<int>(get32(data, 0));
      image.height = static_cast<int>(get32(data, 4));
      depth = static_cast<unsigned char>(data[8]);
      colour = static_cast<unsigned char>(data[9]);
      interlace = static_cast<unsigned char>(data[12]);
    } else if (type == "tEXt") {
      const size_t nul = data.find('\0');
      if (nul != std::string_view::npos) {
        image.text[std::string(data.substr(0, nul))] = std::string(data.substr(nul + 1));
      }
    } else if (type == "IDAT") {
      packed.append(data);
    } else if (type == "IEND") {
      ended = true;
      break;
    }
    at += 12 + length;
  }
  if (!ended || image.width <= 0 || image.height <= 0) return std::nullopt;
  const int channels_of[7] = {1, 0, 3, 0, 2, 0, 4};
  image.channels = colour >= 0 && colour <= 6 ? channels_of[colour] : 0;
  if (depth != 8 || image.channels == 0 || interlace != 0) {
    why = PngProblem::Unsupported;
    return std::nullopt;
  }
  if (pixels) {
    const size_t bpp = size_t(image.channels), stride = size_t(image.width) * bpp;
    const size_t expected = (stride + 1) * size_t(image.height);
    std::vector<uint8_t> raw(expected + 1);  // one spare byte: more data than that is broken
    uLongf raw_size = static_cast<uLongf>(raw.size());
    const int status =
        uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(packed.data()),
                   static_cast<uLong>(packed.size()));
    if (status != Z_OK || raw_size != expected) return std::nullopt;
    image.pixels.resize(stride * size_t(image.height));
    const std::vector<uint8_t> zeros(stride, 0);
    for (int y = 0; y < image.height; ++y) {
      const uint8_t* in = &raw[size_t(y) * (stride + 1)];
      const int type = in[0];
      if (type > 4) return std::nullopt;
      uint8_t* row = &image.pixels[size_t(y) * stride];
      const uint8_t* prior = y > 0 ? row - stride : zeros.data();
      for (size_t i = 0; i < stride; ++i) {
        row[i] = static_cast<uint8_t>(in[1 + i] + predict(type, row, prior, i, bpp));
      }
    }
  }
  why = PngProblem::None;
  return image;
}

std::unique_ptr<AtomicFile> write_checked_png(const std::string& path, int width, int height,
                                              const std::vector<uint8_t>& rgb,
                                              const PngText& text) {
  return write_checked(path, encode_png(width, height, rgb, text), [&](const std::string& written) {
    std::ifstream in(written, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::optional<PngImage> back = decode_png(bytes);
    if (!back) return std::string("the written file does not read back");
    if (back->width != width || back->height != height || back->channels != 3) {
      return std::string("the written file reads back as a different image");
    }
    if (back->pixels != rgb) return std::string("the written file reads back with other pixels");
    if (back->text != text) return std::string("the written file reads back with other text");
    return std::string();
  });
}

}  // namespace walk
