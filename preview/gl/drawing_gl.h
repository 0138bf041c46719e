// Draws a walk::Drawing in the current pixel space (origin top-left), mark by mark in its
// order: rectangles, lines and dashed polylines (as line stipples), circles and anchored
// texts; the live plot and the side view's ground marks. Arcs, groups and SVG markup are
// the handout's, which the class view never draws.
#pragma once

#include "preview/gl/text.h"
#include "solver/io/drawing.h"

namespace preview {

void draw_drawing(const TextRenderer& text, const walk::Drawing& drawing);

// A filled axis-aligned rectangle in the current colour, from (x, y), w wide and h high.
void fill_rect(double x, double y, double w, double h);

}  // namespace preview
