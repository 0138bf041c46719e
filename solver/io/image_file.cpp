#include "solver/io/image_file.h"

#include <OpenImageIO/filesystem.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include "solver/model/input_error.h"

namespace walk {

namespace fs = std::filesystem;

namespace {

// Why the image at `path` is not the one asked for, or "" when it is.
std::string read_back_error(const std::string& path, const OIIO::ImageSpec& spec,
                            OIIO::TypeDesc type, const void* pixels) {
  std::error_code ec;
  if (fs::file_size(path, ec) == 0 || ec) return "the image writer wrote nothing";
  auto in = OIIO::ImageInput::open(path);
  if (!in) return "the written file does not read back: " + OIIO::geterror();
  const OIIO::ImageSpec& got = in->spec();
  if (got.width != spec.width || got.height != spec.height || got.nchannels != spec.nchannels) {
    return "the written file reads back as a different image";
  }
  // OpenEXR stores channels by name, so they may come back in another order.
  std::vector<int> where(size_t(spec.nchannels));
  for (int c = 0; c < spec.nchannels; ++c) {
    where[size_t(c)] = spec.channelnames.empty() ? c : got.channelindex(spec.channelnames[c]);
    if (where[size_t(c)] < 0) return "the written file lacks channel " + spec.channelnames[c];
  }
  const size_t value = type.size(), channels = size_t(spec.nchannels);
  const size_t count = size_t(spec.width) * spec.height;
  std::vector<unsigned char> back(count * channels * value);
  const bool read = in->read_image(0, 0, 0, spec.nchannels, type, back.data());
  std::string error = read ? "" : "the written file does not read back: " + in->geterror();
  in->close();
  const auto* wrote = static_cast<const unsigned char*>(pixels);
  for (size_t i = 0; read && error.empty() && i < count; ++i) {
    for (size_t c = 0; c < channels; ++c) {
      if (std::memcmp(&wrote[(i * channels + c) * value],
                      &back[(i * channels + size_t(where[c])) * value], value) != 0) {
        error = "the written file reads back with other pixels";
        break;
      }
    }
  }
  return error;
}

}  // namespace

void write_or_say_disk_full(AtomicFile& file, std::string_view bytes) {
  try {
    file.write(bytes);
  } catch (const InputError& e) {
    if (std::string(e.what()).find(std::strerror(ENOSPC)) == std::string::npos) throw;
    throw InputError("no space left writing " + file.target() + " (" +
                     std::to_string(bytes.size()) + " bytes)");
  }
}

std::unique_ptr<AtomicFile> write_checked_image(const std::string& path, const char* format,
                                                const OIIO::ImageSpec& spec, OIIO::TypeDesc type,
                                                const void* pixels) {
  auto made = std::make_unique<AtomicFile>(path);
  AtomicFile& file = *made;
  auto out = OIIO::ImageOutput::create(format);
  OIIO::Filesystem::IOVecOutput memory;
  bool ok = out && out->supports("ioproxy") && out->set_ioproxy(&memory) &&
            out->open(file.path(), spec) && out->write_image(type, pixels);
  std::string error = out ? out->geterror() : OIIO::geterror();
  if (out) ok = out->close() && ok;
  if (ok) {
    const std::vector<unsigned char>& bytes = memory.buffer();
    write_or_say_disk_full(file, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
    error = read_back_error(file.path(), spec, type, pixels);
  }
  if (!ok || !error.empty()) {
    if (error.empty()) error = out ? out->geterror() : "the image writer failed";
    throw InputError("cannot write " + path + ": " + error);
  }
  return made;
}

}  // namespace walk
