// --snapshot: one picture drawn off-screen and written as PNG, no user input. Also what
// `s` uses for a screenshot of the window.
#pragma once

#include <functional>
#include <string>

#include "preview/controller.h"
#include "preview/gl/frame_draw.h"
#include "preview/options.h"
#include "preview/render_launcher.h"

namespace preview {

// Draws the current frame at `size` into an off-screen target and writes it to `path`.
void write_snapshot(const FrameDrawer& drawer, const ViewState& state, Size size, int samples,
                    const std::string& path);

// The file name stem for the current frame, e.g. "preview-stick-lift-f0031".
std::string snapshot_stem(const ViewState& state);

// Carries out what keys asked for that needs GL or a process (s: a screenshot into out/,
// r: walk-render in the background) and says on screen how it went. `on_saved` is told
// each screenshot's path.
void serve_requests(ViewState& state, const FrameDrawer& drawer, RenderLauncher& launcher,
                    Size size, int samples,
                    const std::function<void(const std::string&)>& on_saved = {});

}  // namespace preview
