#include "raytrace/app/image_io.h"

#include <OpenImageIO/imageio.h>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "solver/io/atomic_file.h"
#include "solver/io/image_file.h"
#include "solver/model/input_error.h"

namespace walk::rt {

namespace fs = std::filesystem;

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void apply_metadata(OIIO::ImageSpec& spec, const Metadata& metadata) {
  spec.attribute("Software", "walk-render");
  for (const auto& [key, value] : metadata) spec.attribute(key, value);
}

// Encoded and checked by the one image writer (solver/io/image_file.h), in the format the
// user's name says: the temporary of a link to a device has no extension.
std::unique_ptr<AtomicFile> write_checked(const std::string& path, const OIIO::ImageSpec& spec,
                                          OIIO::TypeDesc type, const void* pixels) {
  const char* format = format_of(path) == ImageFormat::Png ? "png" : "exr";
  return write_checked_image(path, format, spec, type, pixels);
}

std::unique_ptr<AtomicFile> srgb8_file(const std::string& path, int width, int height,
                                       const std::vector<uint8_t>& rgb, const Metadata& metadata) {
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  apply_metadata(spec, metadata);
  return write_checked(path, spec, OIIO::TypeDesc::UINT8, rgb.data());
}

std::unique_ptr<AtomicFile> image_file(const std::string& path, const Image& image,
                                       const ToneSettings& tone, const Metadata& metadata) {
  if (format_of(path) == ImageFormat::Png) {
    return srgb8_file(path, image.width, image.height, to_srgb8(image, tone), metadata);
  }
  // EXR: colour, then the auxiliary layers under their conventional names.
  constexpr int kChannels = 10;
  OIIO::ImageSpec spec(image.width, image.height, kChannels, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"R",        "G",        "B",        "albedo.R", "albedo.G",
                       "albedo.B", "normal.X", "normal.Y", "normal.Z", "Z"};
  spec.z_channel = 9;
  spec.attribute("compression", "zip");
  apply_metadata(spec, metadata);
  std::vector<float> pixels(size_t(image.width) * image.height * kChannels);
  for (size_t i = 0; i < image.color.size(); ++i) {
    float* p = &pixels[i * kChannels];
    for (int c = 0; c < 3; ++c) {
      p[c] = image.color[i][c];
      p[3 + c] = image.albedo[i][c];
      p[6 + c] = image.normal[i][c];
    }
    p[9] = image.depth[i];
  }
  return write_checked(path, spec, OIIO::TypeDesc::FLOAT, pixels.data());
}

}  // namespace

ImageFormat format_of(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".exr") return ImageFormat::Exr;
  throw InputError("-o " + path + ": unknown image type '" + ext + "' (allowed: .png, .exr)");
}

OutputBatch::OutputBatch() = default;
OutputBatch::~OutputBatch() = default;

void OutputBatch::add_image(const std::string& path, const Image& image, const ToneSettings& tone,
                            const Metadata& metadata) {
  files_.push_back(image_file(path, image, tone, metadata));
}

void OutputBatch::add_srgb8(const std::string& path, int width, int height,
                            const std::vector<uint8_t>& rgb, const Metadata& metadata) {
  files_.push_back(srgb8_file(path, width, height, rgb, metadata));
}

void OutputBatch::add_text(const std::string& path, std::string_view text) {
  auto file = std::make_unique<AtomicFile>(path);
  write_or_say_disk_full(*file, text);
  files_.push_back(std::move(file));
}

void OutputBatch::commit() {
  // Everything is written and checked by now; what is left is a rename each.
  for (const std::unique_ptr<AtomicFile>& file : files_) file->commit();
  files_.clear();
}

void write_srgb8(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb,
                 const Metadata& metadata) {
  OutputBatch batch;
  batch.add_srgb8(path, width, height, rgb, metadata);
  batch.commit();
}

void write_image(const std::string& path, const Image& image, const ToneSettings& tone,
                 const Metadata& metadata) {
  OutputBatch batch;
  batch.add_image(path, image, tone, metadata);
  batch.commit();
}

std::optional<Metadata> read_metadata(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    OIIO::geterror();  // clear it
    return std::nullopt;
  }
  Metadata metadata;
  for (const OIIO::ParamValue& p : in->spec().extra_attribs) {
    if (p.type() == OIIO::TypeDesc::STRING) metadata[p.name().string()] = p.get_string();
  }
  in->close();
  return metadata;
}

namespace {

// CRC-32 as PNG uses it (ISO 3309, polynomial 0xEDB88320), over the chunk type and data.
uint32_t png_crc(const unsigned char* bytes, size_t size) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  uint32_t c = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) c = table[(c ^ bytes[i]) & 0xFFu] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

// Whether the PNG's chunks run whole, each CRC right, up to IEND. Checked before libpng
// decodes it: libpng reports a short file on stderr itself ("libpng error: …").
bool png_chunks_intact(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto* bytes = reinterpret_cast<const unsigned char*>(file.data());
  constexpr size_t kSignature = 8;
  auto be32 = [&](size_t at) {
    return uint32_t(bytes[at]) << 24 | uint32_t(bytes[at + 1]) << 16 |
           uint32_t(bytes[at + 2]) << 8 | uint32_t(bytes[at + 3]);
  };
  for (size_t at = kSignature; at + 12 <= file.size();) {
    const size_t length = be32(at);
    if (length > file.size() - at - 12) return false;  // cut short inside this chunk
    if (png_crc(bytes + at + 4, length + 4) != be32(at + 8 + length)) return false;
    if (file.compare(at + 4, 4, "IEND") == 0) return true;
    at += 12 + length;
  }
  return false;
}

}  // namespace

bool reads_whole(const std::string& path) {
  if (format_of(path) == ImageFormat::Png && !png_chunks_intact(path)) return false;
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> pixels(size_t(spec.width) * spec.height * size_t(spec.nchannels));
  const bool ok = in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, pixels.data());
  in->geterror();  // a short file is an answer here, not an error to report
  in->close();
  return ok;
}

std::optional<std::vector<uint8_t>> read_srgb8(const std::string& path, int* width, int* height) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    OIIO::geterror();
    return std::nullopt;
  }
  const OIIO::ImageSpec& spec = in->spec();
  *width = spec.width;
  *height = spec.height;
  std::vector<uint8_t> rgb(size_t(spec.width) * spec.height * 3);
  // Channels 0–2 whatever the file has (an alpha channel is dropped).
  const bool ok = in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, rgb.data());
  in->close();
  if (!ok) return std::nullopt;
  return rgb;
}

}  // namespace walk::rt
