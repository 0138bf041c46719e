// --snapshot: one picture drawn off-screen and written as PNG, no user input. Also what
// `s` uses for a screenshot of the window.
#pragma once

#include <string>

#include "preview/controller.h"
#include "preview/frame_draw.h"
#include "preview/options.h"

namespace preview {

// Draws the current frame at `size` into an off-screen target and writes it to `path`.
void write_snapshot(const FrameDrawer& drawer, const ViewState& state, Size size, int samples,
                    const std::string& path);

// The file name stem for the current frame, e.g. "preview-stick-lift-f0031".
std::string snapshot_stem(const ViewState& state);

}  // namespace preview
