// The 2-D layer over the 3-D view: the head-up panel, the lesson's panel, the notice band,
// the parameter panel, the help overlay and labels. Each is text on a translucent dark
// panel, placed and wrapped by preview/screen_layout.h, sized from the window's height so
// it reads from the back of a classroom.
#pragma once

#include <string>
#include <vector>

#include "preview/gl/text.h"
#include "preview/hud_text.h"
#include "preview/screen_layout.h"

namespace preview {

void draw_panel(const PixelRect& rect, float opacity = 0.72f);
void draw_hud(const TextRenderer& text, const std::vector<HudLine>& lines, const PixelRect& rect,
              double px);
// Its lines, and a scroll bar with ↑ / ↓ marks when some are out of view.
void draw_text_panel(const TextRenderer& text, const TextPanel& panel);
void draw_param_panel(const TextRenderer& text, const ViewState& state,
                      const ParamPanelLayout& panel);
void draw_help(const TextRenderer& text, int width, int height);
// A label in its box, with a dark backing so it reads over the ground, and its leader line
// to the point it names where it was moved off the figure.
void draw_label(const TextRenderer& text, const PlacedLabel& label, double px, const Rgb& colour);

}  // namespace preview
