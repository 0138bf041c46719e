// Draws a preview::ScreenDrawing (rectangles, stippled polylines, anchored texts) in the
// current pixel space: the angle plot and the side view's ground marks.
#pragma once

#include "preview/gl/text.h"
#include "preview/screen_drawing.h"

namespace preview {

void draw_screen_drawing(const TextRenderer& text, const ScreenDrawing& drawing);

}  // namespace preview
