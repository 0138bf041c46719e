// walk_image_codec.so: images encoded by OpenImageIO into the caller's sink and decoded
// from files (image_codec_module.h says why a module).
#include "raytrace/app/image_codec_module.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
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

// The writer's output, handed to the sink as it comes instead of gathered in memory: a
// 1280x720 EXR is 19 MB, which a vector grown by doubling copied about twice over, and
// the caller copied once more, every page of each copy a fault.
class SinkOutput final : public OIIO::Filesystem::IOProxy {
 public:
  SinkOutput(WalkByteSink sink, void* context)
      : IOProxy("", Write), sink_(sink), context_(context) {}
  const char* proxytype() const override { return "walk_sink"; }
  size_t write(const void* buf, size_t size) override {
    const size_t wrote = pwrite(buf, size, m_pos);
    m_pos += int64_t(wrote);
    return wrote;
  }
  size_t pwrite(const void* buf, size_t size, int64_t offset) override {
    if (refused_ || offset < 0) return 0;
    if (sink_(context_, static_cast<const unsigned char*>(buf), size, uint64_t(offset)) != 0) {
      refused_ = true;  // the caller says why; the writer only needs to stop
      return 0;
    }
    end_ = std::max(end_, offset + int64_t(size));
    return size;
  }
  size_t size() const override { return size_t(end_); }
  bool refused() const { return refused_; }

 private:
  WalkByteSink sink_;
  void* context_;
  int64_t end_ = 0;
  bool refused_ = false;
};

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
  SinkOutput file(sink, sink_context);
  bool ok = out && out->supports("ioproxy") && out->set_ioproxy(&file) &&
            out->open(file_name, spec) && out->write_image(type, pixels);
  std::string reason = out ? out->geterror() : OIIO::geterror();
  if (out) ok = out->close() && ok;
  ok = ok && !file.refused();
  if (!ok) {
    if (reason.empty() && out) reason = out->geterror();
    if (reason.empty() && file.refused()) reason = "the file refused a write";
    return fail(1, reason.empty() ? "the image writer failed" : reason, error, error_size);
  }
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
    const OIIO::TypeDesc want = type_of(is_float);
    const bool native = spec.channelformats.empty() && spec.format == want;
    if (!in->read_image(0, 0, 0, count, native ? OIIO::TypeDesc::UNKNOWN : want, pixels)) {
      status = fail(kWalkImageShort, in->geterror(), error, error_size);
    }
  }
  in->close();
  return status;
}
