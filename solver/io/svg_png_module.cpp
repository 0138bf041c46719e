// walk_svg_png.so: the SVG text rendered by librsvg into a cairo image surface, which
// cairo encodes as PNG into the caller's buffer (svg_png_module.h says why a module).
#include "solver/io/svg_png_module.h"

#include <cairo.h>
#include <librsvg/rsvg.h>

#include <cstdio>
#include <memory>
#include <string>

namespace {

template <typename T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Surface = std::unique_ptr<cairo_surface_t, Deleter<cairo_surface_t, cairo_surface_destroy>>;
using Context = std::unique_ptr<cairo_t, Deleter<cairo_t, cairo_destroy>>;

void release_handle(RsvgHandle* handle) {
  g_object_unref(handle);
}
using Handle = std::unique_ptr<RsvgHandle, Deleter<RsvgHandle, release_handle>>;

int fail(const std::string& reason, char* error, std::size_t error_size) {
  if (error_size > 0) std::snprintf(error, error_size, "%s", reason.c_str());
  return 1;
}

// Takes ownership of a GError and says what it said.
std::string message(GError* e) {
  std::string text = e ? e->message : "unknown error";
  if (e) g_error_free(e);
  return text;
}

struct Sink {
  WalkPngSink write;
  void* context;
};

cairo_status_t write_piece(void* closure, const unsigned char* data, unsigned int length) {
  const Sink* sink = static_cast<const Sink*>(closure);
  sink->write(sink->context, data, length);
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) int walk_svg_to_png(
    const char* svg, std::size_t svg_size, int width, int height, WalkPngSink sink,
    void* sink_context, char* error, std::size_t error_size) {
  if (width <= 0 || height <= 0) {
    return fail(
        "the plot has no pixels (" + std::to_string(width) + " x " + std::to_string(height) + ")",
        error, error_size);
  }
  GError* e = nullptr;
  const Handle handle(
      rsvg_handle_new_from_data(reinterpret_cast<const guint8*>(svg), svg_size, &e));
  if (!handle) return fail("librsvg cannot read the plot's SVG: " + message(e), error, error_size);
  // RGB, no alpha: the plot paints its own background, as the PNG did before.
  const Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    return fail(cairo_status_to_string(cairo_surface_status(surface.get())), error, error_size);
  }
  {
    const Context cr(cairo_create(surface.get()));
    const RsvgRectangle viewport{0.0, 0.0, static_cast<double>(width), static_cast<double>(height)};
    if (!rsvg_handle_render_document(handle.get(), cr.get(), &viewport, &e)) {
      return fail("librsvg cannot draw the plot: " + message(e), error, error_size);
    }
  }
  cairo_surface_flush(surface.get());
  Sink out{sink, sink_context};
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface.get(), write_piece, &out);
  if (status != CAIRO_STATUS_SUCCESS) {
    return fail(std::string("cairo cannot encode the PNG: ") + cairo_status_to_string(status),
                error, error_size);
  }
  return 0;
}
