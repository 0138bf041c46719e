// --bench-fps N: draws N frames of the walk in the window as fast as it can (each one
// finished and swapped) and prints the rate, for docs/preview.md.
#pragma once

#include <string>

#include "preview/controller.h"
#include "preview/gl/frame_draw.h"
#include "preview/options.h"

namespace preview {

// Returns the line to print.
std::string run_bench(ViewState& state, const PreviewOptions& options, const FrameDrawer& drawer);

}  // namespace preview
