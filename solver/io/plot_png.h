// The plot as a PNG: the SVG text that to_svg() writes, rendered by librsvg, so the PNG and
// the SVG are one drawing and cannot differ. librsvg lives in a module loaded only for a
// .png plot (svg_png_module.h), so walk-solve itself starts as fast as without it.
#pragma once

#include <string>

#include "solver/io/plot.h"

namespace walk {

// The drawing's PNG encoding: to_svg(scene) rendered at scene.width × scene.height pixels.
// Throws InputError when the module cannot be loaded or cannot draw the SVG.
std::string plot_png(const Drawing& scene);

// plot_png(scene), written atomically to `path` (write_file_atomically).
void write_plot_png(const Drawing& scene, const std::string& path);

}  // namespace walk
