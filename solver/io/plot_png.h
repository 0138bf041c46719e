// The plot's scene (plot.h) as a PNG, through FreeType (labels) and libpng. A library of its
// own (walk_plot_png) so that walk_solver links no image library; walk-solve links both.
// (Not OpenImageIO: it pulls ~250 shared libraries into walk-solve, a second of start-up
// on every run, and its 2.4 render_text cannot draw the Greek labels.)
#pragma once

#include <string>

#include "solver/io/plot.h"

namespace walk {

// Rasterizes the scene (antialiased rectangles and strokes, FreeType for the labels in
// DejaVu Sans, the font the SVG asks for first), and writes it atomically to `path` with
// libpng. Throws InputError when the font is missing or the file cannot be written.
void write_plot_png(const PlotScene& scene, const std::string& path);

}  // namespace walk
