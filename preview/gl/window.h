// The interactive class view: GLUT's main loop and its callbacks. GLUT's C callbacks take
// no user pointer, so this file alone holds the one global: the running window.
#pragma once

#include <string>
#include <vector>

#include "preview/controller.h"
#include "preview/options.h"

namespace preview {

// Replays `replay` (from --keys), then runs until the window is closed or q/Esc is pressed.
// The GL window must be open.
void run_window(ViewState& state, const PreviewOptions& options,
                const std::vector<std::string>& replay);

}  // namespace preview
