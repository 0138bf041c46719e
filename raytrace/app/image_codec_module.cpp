// walk_image_codec.so: OpenEXR images encoded into the caller's sink and decoded from files
// (image_codec_module.h says why a module), with OpenEXR's own library: it loads in a few
// milliseconds, where OpenImageIO, which wrote them before, took 0.35–0.4 s to load.
#include "raytrace/app/image_codec_module.h"

#include <Imath/half.h>
#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

int fail(int status, const std::string& reason, char* error, std::size_t error_size) {
  if (error_size > 0) std::snprintf(error, error_size, "%s", reason.c_str());
  return status;
}

// Metadata keys under OpenImageIO's names (which our files were first written with, and
// which oiiotool shows) and the standard EXR attributes they are stored as.
struct KeyName {
  const char* ours;
  const char* exr;
};
constexpr KeyName kStandardKeys[] = {{"ImageDescription", "comments"}, {"DateTime", "capDate"}};

std::string exr_key(const std::string& key) {
  for (const KeyName& k : kStandardKeys) {
    if (key == k.ours) return k.exr;
  }
  return key;
}
std::string our_key(const std::string& key) {
  for (const KeyName& k : kStandardKeys) {
    if (key == k.exr) return k.ours;
  }
  return key;
}

// "YYYY:MM:DD HH:MM:SS" in local time, the TIFF/EXIF form capDate takes.
std::string date_now() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y:%m:%d %H:%M:%S", &local);
  return text;
}

// ZIP compresses each block of 16 rows on its own: OpenEXR's pool does them in parallel,
// a pool the library keeps for the process (it has none until asked).
void use_every_core() {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (Imf::globalThreadCount() != cores) Imf::setGlobalThreadCount(cores);
}

// The encoder's output, handed to the sink as it comes (each piece with its offset: OpenEXR
// goes back to fill in its table of line-block offsets when the file is closed).
class SinkStream final : public Imf::OStream {
 public:
  SinkStream(const char* file_name, WalkByteSink sink, void* context)
      : Imf::OStream(file_name), sink_(sink), context_(context) {}
  void write(const char c[], int n) override {
    if (sink_(context_, reinterpret_cast<const unsigned char*>(c), std::size_t(n), position_) !=
        0) {
      throw std::runtime_error("the file refused a write");  // the caller says why
    }
    position_ += uint64_t(n);
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t position) override { position_ = position; }

 private:
  WalkByteSink sink_;
  void* context_;
  uint64_t position_ = 0;
};

// The image as OpenEXR channels: float layers stay float; 8-bit values become half
// floats v/255, as OpenImageIO stored them (EXR has no 8-bit channels).
void encode(const WalkImageLayout& layout, const void* pixels, const char* file_name,
            WalkByteSink sink, void* context) {
  const int n = layout.channels;
  std::vector<std::string> names(static_cast<size_t>(n));
  for (int c = 0; c < n; ++c) {
    names[size_t(c)] = layout.channel_names ? layout.channel_names[c]
                       : c < 4              ? std::string(1, "RGBA"[c])
                                            : "channel" + std::to_string(c);
  }
  Imf::Header header(layout.width, layout.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  header.insert("Software", Imf::StringAttribute("walk-render"));
  header.insert("capDate", Imf::StringAttribute(date_now()));
  for (int i = 0; i < layout.attribute_count; ++i) {
    header.insert(exr_key(layout.attributes[2 * i]),
                  Imf::StringAttribute(layout.attributes[2 * i + 1]));
  }
  const size_t count = size_t(layout.width) * size_t(layout.height);
  std::vector<half> halves;
  if (layout.is_float == 0) {
    const auto* bytes = static_cast<const unsigned char*>(pixels);
    halves.resize(count * size_t(n));
    for (size_t i = 0; i < halves.size(); ++i) halves[i] = half(float(bytes[i]) / 255.0f);
  }
  const Imf::PixelType type = layout.is_float != 0 ? Imf::FLOAT : Imf::HALF;
  const size_t value_size = layout.is_float != 0 ? sizeof(float) : sizeof(half);
  const char* base = layout.is_float != 0 ? static_cast<const char*>(pixels)
                                          : reinterpret_cast<const char*>(halves.data());
  Imf::FrameBuffer frame;
  for (int c = 0; c < n; ++c) {
    header.channels().insert(names[size_t(c)], Imf::Channel(type));
    // Slices only read, though OpenEXR's type says char*.
    frame.insert(names[size_t(c)],
                 Imf::Slice(type, const_cast<char*>(base + size_t(c) * value_size),
                            size_t(n) * value_size, size_t(n) * value_size * size_t(layout.width)));
  }
  use_every_core();
  SinkStream stream(file_name, sink, context);
  Imf::OutputFile file(stream, header);
  file.setFrameBuffer(frame);
  file.writePixels(layout.height);
}

// The file's channels in the order a reader expects them: R, G, B, A first (a colour
// image's channels 0–2 are its colour), then the others as the file lists them (by name).
std::vector<std::string> reading_order(const Imf::ChannelList& channels) {
  std::vector<std::string> names;
  for (const char* first : {"R", "G", "B", "A"}) {
    if (channels.findChannel(first)) names.emplace_back(first);
  }
  for (auto c = channels.begin(); c != channels.end(); ++c) {
    if (std::find(names.begin(), names.end(), c.name()) == names.end())
      names.emplace_back(c.name());
  }
  return names;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int walk_image_encode(
    const WalkImageLayout* layout, const void* pixels, const char* file_name, WalkByteSink sink,
    void* sink_context, char* error, std::size_t error_size) {
  try {
    encode(*layout, pixels, file_name, sink, sink_context);
  } catch (const std::exception& e) {
    return fail(1, e.what(), error, error_size);
  }
  return 0;
}

extern "C" __attribute__((visibility("default"))) int walk_image_read(const char* path,
                                                                      int channels, int is_float,
                                                                      const WalkImageReader* reader,
                                                                      char* error,
                                                                      std::size_t error_size) {
  std::unique_ptr<Imf::InputFile> in;
  try {
    in = std::make_unique<Imf::InputFile>(path);
  } catch (const std::exception& e) {
    return fail(kWalkImageUnopenable, e.what(), error, error_size);
  }
  const Imf::Header& header = in->header();
  const Imath::Box2i window = header.dataWindow();
  const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
  const std::vector<std::string> names = reading_order(header.channels());
  std::vector<const char*> name_pointers;
  for (const std::string& name : names) name_pointers.push_back(name.c_str());
  void* pixels = reader->header(reader->context, width, height, static_cast<int>(names.size()),
                                name_pointers.data());
  for (auto a = header.begin(); a != header.end(); ++a) {
    if (const auto* text = dynamic_cast<const Imf::StringAttribute*>(&a.attribute())) {
      reader->attribute(reader->context, our_key(a.name()).c_str(), text->value().c_str());
    }
  }
  if (!pixels) return kWalkImageRead;
  const size_t count = size_t(channels < 0 ? int(names.size()) : channels);
  const size_t values = size_t(width) * size_t(height) * count;
  // Floats straight into the caller's buffer; bytes through floats, rounded and clamped.
  std::vector<float> floats(is_float != 0 ? 0 : values);
  char* base = is_float != 0 ? static_cast<char*>(pixels) : reinterpret_cast<char*>(floats.data());
  const size_t x_stride = count * sizeof(float), y_stride = x_stride * size_t(width);
  // Slices address the data window's pixels from (0, 0) of the file's coordinates.
  const std::ptrdiff_t origin = -std::ptrdiff_t(window.min.x) * std::ptrdiff_t(x_stride) -
                                std::ptrdiff_t(window.min.y) * std::ptrdiff_t(y_stride);
  Imf::FrameBuffer frame;
  for (size_t c = 0; c < count && c < names.size(); ++c) {
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, base + origin + std::ptrdiff_t(c * sizeof(float)),
                                      x_stride, y_stride));
  }
  try {
    // A cut file opens (OpenEXR rebuilds the offsets it lacks) but is not complete.
    if (!in->isComplete()) throw std::runtime_error("the file ends before its last pixels");
    in->setFrameBuffer(frame);
    in->readPixels(window.min.y, window.max.y);
  } catch (const std::exception& e) {
    return fail(kWalkImageShort, e.what(), error, error_size);
  }
  if (is_float == 0) {
    auto* bytes = static_cast<unsigned char*>(pixels);
    for (size_t i = 0; i < values; ++i) {
      const float v = std::isnan(floats[i]) ? 0.0f : std::clamp(floats[i], 0.0f, 1.0f);
      bytes[i] = static_cast<unsigned char>(v * 255.0f + 0.5f);
    }
  }
  return kWalkImageRead;
}
