// The 2-D layer over the 3-D view: the head-up panel, the lesson's narrative, the notice
// line, the help overlay and labels. Each is text on a translucent dark panel, sized from
// the window's height so it reads from the back of a classroom.
#pragma once

#include <string>
#include <vector>

#include "preview/gl/text.h"
#include "preview/hud_text.h"

namespace preview {

struct PixelRect {
  double x, y, width, height;  // origin top-left
};

// The font size for a window of this height.
double font_px(int window_height);

void draw_panel(const PixelRect& rect, float opacity = 0.72f);
void draw_hud(const TextRenderer& text, const std::vector<HudLine>& lines, const PixelRect& rect);
void draw_narrative(const TextRenderer& text, const std::string& title,
                    const std::string& narrative, const std::string& equation,
                    const PixelRect& area, double px);
void draw_notice(const TextRenderer& text, const std::string& notice, const PixelRect& area,
                 double px);
void draw_help(const TextRenderer& text, int width, int height);
// A label centred on (x, y), with a dark backing so it reads over the ground.
void draw_label(const TextRenderer& text, const std::string& label, double x, double y, double px,
                const Rgb& colour);

// Breaks `text` into lines no wider than `width`.
std::vector<std::string> wrap_text(const TextRenderer& text, const std::string& words, double width,
                                   double px);

}  // namespace preview
