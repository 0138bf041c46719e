// walk_image_codec.so: images encoded into memory and decoded from files by OpenImageIO
// (image_codec_module.h says why a module).
#include "raytrace/app/image_codec_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <string>
#include <vector>

namespace {

int fail(int status, const std::string& reason, char* error, std::size_t error_size) {
  if (error_size > 0) std::snprintf(error, error_size, "%s", reason.c_str());
  return status;
}

OIIO::TypeDesc type_of(int is_float) {
  return is_float != 0 ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int walk_image_encode(
    const WalkImageLayout* layout, const void* pixels, const char* file_name, WalkByteSink sink,
    void* sink_context, char* error, std::size_t error_size) {
  const OIIO::TypeDesc type = type_of(layout->is_float);
  OIIO::ImageSpec spec(layout->width, layout->height, layout->channels, type);
  if (layout->channel_names) {
    spec.channelnames.assign(layout->channel_names, layout->channel_names + layout->channels);
  }
  spec.z_channel = layout->z_channel;
  if (layout->compression) spec.attribute("compression", layout->compression);
  spec.attribute("Software", "walk-render");
  for (int i = 0; i < layout->attribute_count; ++i) {
    spec.attribute(layout->attributes[2 * i], layout->attributes[2 * i + 1]);
  }
  auto out = OIIO::ImageOutput::create(layout->format);
  OIIO::Filesystem::IOVecOutput memory;
  bool ok = out && out->supports("ioproxy") && out->set_ioproxy(&memory) &&
            out->open(file_name, spec) && out->write_image(type, pixels);
  std::string reason = out ? out->geterror() : OIIO::geterror();
  if (out) ok = out->close() && ok;
  if (!ok) {
    if (reason.empty() && out) reason = out->geterror();
    return fail(1, reason.empty() ? "the image writer failed" : reason, error, error_size);
  }
  const std::vector<unsigned char>& bytes = memory.buffer();
  sink(sink_context, bytes.data(), bytes.size());
  return 0;
}

extern "C" __attribute__((visibility("default"))) int walk_image_read(const char* path,
                                                                      int channels, int is_float,
                                                                      const WalkImageReader* reader,
                                                                      char* error,
                                                                      std::size_t error_size) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return fail(kWalkImageUnopenable, OIIO::geterror(), error, error_size);
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<const char*> names;
  for (const std::string& name : spec.channelnames) names.push_back(name.c_str());
  void* pixels =
      reader->header(reader->context, spec.width, spec.height, spec.nchannels, names.data());
  for (const OIIO::ParamValue& p : spec.extra_attribs) {
    if (p.type() == OIIO::TypeDesc::STRING) {
      reader->attribute(reader->context, p.name().c_str(), p.get_string().c_str());
    }
  }
  int status = kWalkImageRead;
  if (pixels) {
    const int count = channels < 0 ? spec.nchannels : channels;
    if (!in->read_image(0, 0, 0, count, type_of(is_float), pixels)) {
      status = fail(kWalkImageShort, in->geterror(), error, error_size);
    }
  }
  in->close();
  return status;
}
