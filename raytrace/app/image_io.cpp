#include "raytrace/app/image_io.h"

#include <OpenImageIO/imageio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>

#include "solver/model/input_error.h"

namespace walk::rt {

namespace fs = std::filesystem;

namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// A fresh, unique temporary file beside `path`, with the same extension (OIIO picks the
// format by it).
std::string temporary_beside(const std::string& path) {
  const fs::path target(path);
  const std::string ext = target.extension().string();
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::string name = (dir / ("." + target.stem().string() + ".tmp-XXXXXX" + ext)).string();
  const int fd = mkstemps(name.data(), static_cast<int>(ext.size()));
  if (fd < 0) throw InputError("cannot write " + path + ": " + std::strerror(errno));
  fchmod(fd, 0644);  // mkstemps makes it private; images are for sharing
  ::close(fd);
  return name;
}

void apply_metadata(OIIO::ImageSpec& spec, const Metadata& metadata) {
  spec.attribute("Software", "walk-render");
  for (const auto& [key, value] : metadata) spec.attribute(key, value);
}

// Writes through OIIO to a temporary file and renames it over `path`.
void write_atomically(const std::string& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc type,
                      const void* pixels) {
  const std::string temp = temporary_beside(path);
  auto out = OIIO::ImageOutput::create(temp);
  bool ok = out && out->open(temp, spec) && out->write_image(type, pixels) && out->close();
  std::string error = out ? out->geterror() : OIIO::geterror();
  if (ok) {
    std::error_code ec;
    fs::rename(temp, path, ec);
    if (ec) {
      ok = false;
      error = ec.message();
    }
  }
  if (!ok) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw InputError("cannot write " + path + ": " + error);
  }
}

}  // namespace

ImageFormat format_of(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".exr") return ImageFormat::Exr;
  throw InputError("-o " + path + ": unknown image type '" + ext + "' (allowed: .png, .exr)");
}

void write_srgb8(const std::string& path, int width, int height, const std::vector<uint8_t>& rgb,
                 const Metadata& metadata) {
  OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
  apply_metadata(spec, metadata);
  write_atomically(path, spec, OIIO::TypeDesc::UINT8, rgb.data());
}

void write_image(const std::string& path, const Image& image, const ToneSettings& tone,
                 const Metadata& metadata) {
  if (format_of(path) == ImageFormat::Png) {
    write_srgb8(path, image.width, image.height, to_srgb8(image, tone), metadata);
    return;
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
  write_atomically(path, spec, OIIO::TypeDesc::FLOAT, pixels.data());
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
