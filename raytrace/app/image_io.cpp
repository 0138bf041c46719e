#include "raytrace/app/image_io.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "raytrace/app/image_codec_module.h"
#include "raytrace/huge_page_allocator.h"
#include "solver/base/input_error.h"
#include "solver/io/atomic_file.h"
#include "solver/io/image_file.h"
#include "solver/io/loadable_module.h"

namespace walk::rt {

namespace fs = std::filesystem;

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// The module, loaded for each image (a second load finds it already mapped).
LoadableModule codec() {
  return LoadableModule(kImageCodecModule, "read or write images",
                        "build walk-render with libopenexr-dev");
}

// What an image file is made of, as the module's C interface takes it.
struct Layout {
  int width = 0, height = 0;
  bool is_float = false;
  std::vector<std::string> channel_names;  // empty: the writer's defaults
  Metadata metadata;

  int channels() const { return channel_names.empty() ? 3 : int(channel_names.size()); }
  size_t value_size() const { return is_float ? sizeof(float) : sizeof(uint8_t); }
};

// A file's header and pixels as the module reads them.
struct Decoded {
  int width = 0, height = 0, channels = 0;
  std::vector<std::string> channel_names;
  Metadata metadata;
  PixelBuffer<unsigned char> pixels;  // a frame's worth: on 2 MB pages, as the frame's own
  int status = kWalkImageUnopenable;
  std::string error;
};

// Reads `path` through the module: its header and string attributes, and, unless
// `pixels` is false, `channels` channels (-1: all) as floats or bytes.
Decoded decode(const std::string& path, bool pixels, int channels, bool is_float) {
  struct Context {
    Decoded* decoded;
    bool pixels;
    int channels;
    size_t value_size;
  };
  Decoded decoded;
  Context context{&decoded, pixels, channels, is_float ? sizeof(float) : sizeof(uint8_t)};
  WalkImageReader reader{};
  reader.context = &context;
  reader.header = [](void* c, int width, int height, int count, const char* const* names) -> void* {
    auto* ctx = static_cast<Context*>(c);
    Decoded& d = *ctx->decoded;
    d.width = width;
    d.height = height;
    d.channels = count;
    d.channel_names.assign(names, names + count);
    if (!ctx->pixels) return nullptr;
    const int read = ctx->channels < 0 ? count : ctx->channels;
    d.pixels.resize(size_t(width) * height * size_t(read) * ctx->value_size);
    return d.pixels.data();
  };
  reader.attribute = [](void* c, const char* key, const char* value) {
    static_cast<Context*>(c)->decoded->metadata[key] = value;
  };
  const LoadableModule module = codec();
  std::array<char, 512> error{};
  decoded.status = module.entry<WalkImageRead>(kImageReadEntryPoint)(
      path.c_str(), channels, is_float ? 1 : 0, &reader, error.data(), error.size());
  decoded.error = error.data();
  return decoded;
}

// Whether `got`, the same pixels' channels in the order `where` (channel c of `wrote` is
// channel where[c] of `got`), holds `wrote`'s values bit for bit. Word compares, not
// memcmp calls: a 1280x720 EXR has 9.2 million values.
template <class Word>
bool same_values(const unsigned char* wrote, const unsigned char* got, size_t count,
                 const std::vector<size_t>& where) {
  const size_t channels = where.size();
  for (size_t i = 0; i < count * channels; i += channels) {
    for (size_t c = 0; c < channels; ++c) {
      Word a{}, b{};
      std::memcpy(&a, wrote + (i + c) * sizeof(Word), sizeof(Word));
      std::memcpy(&b, got + (i + where[c]) * sizeof(Word), sizeof(Word));
      if (a != b) return false;
    }
  }
  return true;
}

// Why the image written at `path` is not the one asked for, or "" when it is: the file is
// read back, pixels and all, before it may replace anything.
std::string read_back_error(const std::string& path, const Layout& layout, const void* pixels) {
  const Decoded got = decode(path, true, -1, layout.is_float);
  if (got.status == kWalkImageUnopenable)
    return "the written file does not read back: " + got.error;
  const int channels = layout.channels();
  if (got.width != layout.width || got.height != layout.height || got.channels != channels) {
    return "the written file reads back as a different image";
  }
  if (got.status != kWalkImageRead) return "the written file does not read back: " + got.error;
  // OpenEXR stores channels by name, so they may come back in another order.
  const auto count_channels = static_cast<size_t>(channels);
  std::vector<size_t> where(count_channels);
  for (int c = 0; c < channels; ++c) {
    if (layout.channel_names.empty()) {
      where[size_t(c)] = size_t(c);
      continue;
    }
    const auto found = std::find(got.channel_names.begin(), got.channel_names.end(),
                                 layout.channel_names[size_t(c)]);
    if (found == got.channel_names.end()) {
      return "the written file lacks channel " + layout.channel_names[size_t(c)];
    }
    where[size_t(c)] = size_t(found - got.channel_names.begin());
  }
  const size_t count = size_t(layout.width) * layout.height;
  const auto* wrote = static_cast<const unsigned char*>(pixels);
  bool same_order = true;
  for (size_t c = 0; c < count_channels; ++c) same_order = same_order && where[c] == c;
  const bool same =
      same_order
          ? std::memcmp(wrote, got.pixels.data(), count * count_channels * layout.value_size()) == 0
      : layout.is_float ? same_values<uint32_t>(wrote, got.pixels.data(), count, where)
                        : same_values<uint8_t>(wrote, got.pixels.data(), count, where);
  if (!same) return "the written file reads back with other pixels";
  return "";
}

// The encoder's bytes written straight into an AtomicFile's temporary as they come, each
// piece at its offset (OpenEXR goes back to fill in its offset table). The encoder is C
// behind a module, so a failed write is kept, not thrown through it; the pieces after it
// are only counted, so that a full disk is said with the whole file's size.
class FileSink {
 public:
  explicit FileSink(AtomicFile& file) : file_(file) {}

  static int put(void* sink, const unsigned char* data, size_t size, uint64_t offset) {
    static_cast<FileSink*>(sink)->put(data, size, offset);
    return 0;
  }
  // Throws the first failed write's InputError (a full disk as disk_full_error says it).
  void check() const {
    if (disk_full_) throw InputError(disk_full_error(file_.target(), end_));
    if (!error_.empty()) throw InputError(error_);
  }

 private:
  void put(const unsigned char* data, size_t size, uint64_t offset) {
    end_ = std::max(end_, offset + size);
    if (disk_full_ || !error_.empty()) return;
    try {
      file_.write_at(std::string_view(reinterpret_cast<const char*>(data), size), offset);
    } catch (const InputError& e) {
      disk_full_ = is_disk_full(e);
      if (!disk_full_) error_ = e.what();
    }
  }

  AtomicFile& file_;
  bool disk_full_ = false;
  std::string error_;  // another failed write's, or ""
  uint64_t end_ = 0;   // the file's size
};

// Encodes through the module straight into an AtomicFile's temporary and reads it back
// through the module before it may replace anything (solver/io/image_file.h's
// write_checked_with, the one checked writer); the caller puts it in place.
std::unique_ptr<AtomicFile> write_checked(const std::string& path, const Layout& layout,
                                          const void* pixels, Naming naming) {
  std::vector<const char*> names, attributes;
  for (const std::string& name : layout.channel_names) names.push_back(name.c_str());
  for (const auto& [key, value] : layout.metadata) {
    attributes.push_back(key.c_str());
    attributes.push_back(value.c_str());
  }
  const WalkImageLayout c_layout{layout.width,
                                 layout.height,
                                 layout.channels(),
                                 layout.is_float ? 1 : 0,
                                 names.empty() ? nullptr : names.data(),
                                 attributes.data(),
                                 int(layout.metadata.size())};
  std::array<char, 512> error{};
  const LoadableModule module = codec();
  return walk::write_checked_with(
      path,
      [&](AtomicFile& file) {
        FileSink sink(file);
        // The writer is told the name the user gave: the temporary's may lack the extension.
        const int status = module.entry<WalkImageEncode>(kImageEncodeEntryPoint)(
            &c_layout, pixels, path.c_str(), &FileSink::put, &sink, error.data(), error.size());
        sink.check();
        if (status != 0) throw InputError("cannot write " + path + ": " + error.data());
      },
      [&](const std::string& written) { return read_back_error(written, layout, pixels); }, naming);
}

// A PNG's text as OpenImageIO wrote it before, so every reader finds the same keys:
// "Software", and ImageDescription under PNG's own keyword, "Description".
PngText png_text_of(const Metadata& metadata) {
  PngText text(metadata.begin(), metadata.end());
  text["Software"] = "walk-render";
  if (const auto d = text.find("ImageDescription"); d != text.end()) {
    text["Description"] = d->second;
    text.erase(d);
  }
  return text;
}

Metadata metadata_of_png(PngText text) {
  if (const auto d = text.find("Description"); d != text.end()) {
    text["ImageDescription"] = d->second;
    text.erase(d);
  }
  return text;
}

std::optional<std::string> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// PNG, without a module: libspng loads in well under a millisecond, and OpenImageIO, which
// wrote it once, cost more than a small still takes to render.
std::unique_ptr<AtomicFile> png_srgb8(const std::string& path, int width, int height,
                                      const std::vector<uint8_t>& rgb, const Metadata& metadata,
                                      Naming naming) {
  return write_checked_png(path, width, height, rgb, png_text_of(metadata), naming);
}

std::unique_ptr<AtomicFile> png_image(const std::string& path, const Image& image,
                                      const ToneSettings& tone, const Metadata& metadata,
                                      Naming naming) {
  return png_srgb8(path, image.width, image.height, to_srgb8(image, tone), metadata, naming);
}

std::optional<PngImage> png_of(const std::string& path, bool pixels) {
  const std::optional<std::string> bytes = file_bytes(path);
  if (!bytes) return std::nullopt;
  return decode_png(*bytes, nullptr, pixels);
}

std::optional<Metadata> png_metadata(const std::string& path) {
  std::optional<PngImage> png = png_of(path, false);
  if (!png) return std::nullopt;
  return metadata_of_png(std::move(png->text));
}

// Every chunk whole, each CRC right, every pixel inflated, up to IEND.
bool png_reads_whole(const std::string& path) {
  return png_of(path, true).has_value();
}

std::optional<std::vector<uint8_t>> png_read_srgb8(const std::string& path, int* width,
                                                   int* height) {
  std::optional<PngImage> png = png_of(path, true);
  if (!png) return std::nullopt;
  *width = png->width;
  *height = png->height;
  const size_t count = size_t(png->width) * size_t(png->height), n = size_t(png->channels);
  if (n == 3) return std::move(png->pixels);
  std::vector<uint8_t> rgb(count * 3);  // an alpha channel dropped
  for (size_t i = 0; i < count; ++i) {
    for (size_t c = 0; c < 3; ++c) rgb[i * 3 + c] = png->pixels[i * n + c];
  }
  return rgb;
}

std::unique_ptr<AtomicFile> exr_srgb8(const std::string& path, int width, int height,
                                      const std::vector<uint8_t>& rgb, const Metadata& metadata,
                                      Naming naming) {
  Layout layout;  // an EXR of 8-bit values (stored as halves)
  layout.width = width;
  layout.height = height;
  layout.metadata = metadata;
  return write_checked(path, layout, rgb.data(), naming);
}

// EXR: colour, then the auxiliary layers under their conventional names; linear, so the
// tone map is not applied.
std::unique_ptr<AtomicFile> exr_image(const std::string& path, const Image& image,
                                      const ToneSettings& /*tone*/, const Metadata& metadata,
                                      Naming naming) {
  constexpr int kChannels = 10;
  Layout layout;
  layout.width = image.width;
  layout.height = image.height;
  layout.is_float = true;
  layout.channel_names = {"R",        "G",        "B",        "albedo.R", "albedo.G",
                          "albedo.B", "normal.X", "normal.Y", "normal.Z", "Z"};
  layout.metadata = metadata;
  // On 2 MB pages, like the layers it interleaves: 37 MB at 1280x720.
  PixelBuffer<float> pixels(size_t(image.width) * image.height * kChannels);
  for (size_t i = 0; i < image.color.size(); ++i) {
    float* p = &pixels[i * kChannels];
    for (int c = 0; c < 3; ++c) {
      p[c] = image.color[i][c];
      p[3 + c] = image.albedo[i][c];
      p[6 + c] = image.normal[i][c];
    }
    p[9] = image.depth[i];
  }
  return write_checked(path, layout, pixels.data(), naming);
}

std::optional<Metadata> exr_metadata(const std::string& path) {
  Decoded decoded = decode(path, false, -1, false);
  if (decoded.status != kWalkImageRead) return std::nullopt;
  return std::move(decoded.metadata);
}

// A short file is an answer here, not an error to report.
bool exr_reads_whole(const std::string& path) {
  return decode(path, true, -1, true).status == kWalkImageRead;
}

// Channels 0–2 whatever the file has (an alpha channel is dropped).
std::optional<std::vector<uint8_t>> exr_read_srgb8(const std::string& path, int* width,
                                                   int* height) {
  Decoded decoded = decode(path, true, 3, false);
  if (decoded.status != kWalkImageRead) return std::nullopt;
  *width = decoded.width;
  *height = decoded.height;
  return std::vector<uint8_t>(decoded.pixels.begin(), decoded.pixels.end());
}

// OpenEXR's library and thread pool, loaded to write an EXR (OpenImageIO's took 130 MB).
constexpr double kExrLibraryBytes = 2e6;

constexpr ImageCodec kCodecs[] = {
    {"png", ".png", false, 0.0, png_image, png_srgb8, png_metadata, png_reads_whole,
     png_read_srgb8},
    {"exr", ".exr", true, kExrLibraryBytes, exr_image, exr_srgb8, exr_metadata, exr_reads_whole,
     exr_read_srgb8},
};

}  // namespace

std::span<const ImageCodec> image_codecs() {
  return kCodecs;
}

std::vector<std::string> image_format_names() {
  std::vector<std::string> names;
  for (const ImageCodec& codec : image_codecs()) names.emplace_back(codec.name);
  names.emplace_back(kEveryFormat);
  return names;
}

const ImageCodec* codec_named(std::string_view name) {
  for (const ImageCodec& codec : image_codecs()) {
    if (codec.name == name) return &codec;
  }
  return nullptr;
}

const ImageCodec* find_codec_of(const std::string& path) {
  const std::string ext = lower_extension(path);
  for (const ImageCodec& codec : image_codecs()) {
    if (codec.extension == ext) return &codec;
  }
  return nullptr;
}

const ImageCodec& codec_of(const std::string& path) {
  if (const ImageCodec* codec = find_codec_of(path)) return *codec;
  std::string allowed;
  for (const ImageCodec& codec : image_codecs()) {
    allowed += (allowed.empty() ? "" : ", ") + std::string(codec.extension);
  }
  throw InputError("-o " + path + ": unknown image type '" + lower_extension(path) +
                   "' (allowed: " + allowed + ")");
}

std::vector<const ImageCodec*> codecs_of_format(std::string_view format) {
  std::vector<const ImageCodec*> codecs;
  for (const ImageCodec& codec : image_codecs()) {
    if (format == kEveryFormat || codec.name == format) codecs.push_back(&codec);
  }
  return codecs;
}

std::vector<std::string> image_paths(const std::string& path, std::string_view format) {
  std::vector<std::string> paths{path};
  if (format != kEveryFormat) return paths;  // a file's extension decides
  const ImageCodec* own = &codec_of(path);
  for (const ImageCodec* codec : codecs_of_format(format)) {
    if (codec != own) paths.push_back(fs::path(path).replace_extension(codec->extension).string());
  }
  return paths;
}

OutputBatch::OutputBatch() = default;
OutputBatch::~OutputBatch() = default;

void OutputBatch::add_image(const std::string& path, const Image& image, const ToneSettings& tone,
                            const Metadata& metadata, Naming naming) {
  files_.push_back(codec_of(path).write_image(path, image, tone, metadata, naming));
}

void OutputBatch::add_srgb8(const std::string& path, int width, int height,
                            const std::vector<uint8_t>& rgb, const Metadata& metadata,
                            Naming naming) {
  files_.push_back(codec_of(path).write_srgb8(path, width, height, rgb, metadata, naming));
}

void OutputBatch::add_text(const std::string& path, std::string_view text, Naming naming) {
  auto file = std::make_unique<AtomicFile>(path, naming);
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
  batch.add_srgb8(path, width, height, rgb, metadata, Naming::User);
  batch.commit();
}

void write_image(const std::string& path, const Image& image, const ToneSettings& tone,
                 const Metadata& metadata) {
  OutputBatch batch;
  batch.add_image(path, image, tone, metadata, Naming::User);
  batch.commit();
}

std::optional<Metadata> read_metadata(const std::string& path) {
  const ImageCodec* codec = find_codec_of(path);
  return codec ? codec->read_metadata(path) : std::nullopt;
}

bool reads_whole(const std::string& path) {
  return codec_of(path).reads_whole(path);
}

std::optional<std::vector<uint8_t>> read_srgb8(const std::string& path, int* width, int* height) {
  const ImageCodec* codec = find_codec_of(path);
  return codec ? codec->read_srgb8(path, width, height) : std::nullopt;
}

}  // namespace walk::rt
