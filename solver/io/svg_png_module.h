// The one entry point of walk_svg_png.so, the module that turns SVG text into PNG bytes
// with librsvg and cairo. librsvg brings glib, gio and pango (about 40 shared libraries,
// some 60 ms of start-up), so walk-solve does not link it: plot_png.cpp loads the module
// with dlopen only when a .png plot is asked for. A C interface, so that the two sides
// share no C++ objects across the dlopen boundary.
#pragma once

#include <cstddef>

namespace walk {

// The module's file name; the programs look for it in their own folder.
inline constexpr const char* kSvgPngModule = "walk_svg_png.so";
inline constexpr const char* kSvgPngEntryPoint = "walk_svg_to_png";

}  // namespace walk

extern "C" {

// Receives the PNG's bytes, in order, a piece at a time.
typedef void (*WalkPngSink)(void* sink, const unsigned char* data, std::size_t size);

// Renders the SVG document `svg` (`svg_size` bytes of UTF-8) into a width × height RGB
// image and hands its PNG encoding to `sink`. Returns 0 on success; otherwise non-zero,
// with a one-line reason in `error` (NUL-terminated, at most `error_size` bytes).
typedef int (*WalkSvgToPng)(const char* svg, std::size_t svg_size, int width, int height,
                            WalkPngSink sink, void* sink_context, char* error,
                            std::size_t error_size);

int walk_svg_to_png(const char* svg, std::size_t svg_size, int width, int height, WalkPngSink sink,
                    void* sink_context, char* error, std::size_t error_size);
}
