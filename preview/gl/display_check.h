// Whether an X display can be opened, asked before GLUT is (freeglut exits the process
// when it cannot open one).
#pragma once

#include <memory>

namespace preview {

// An open connection to the display, or empty when there is none. Hold it until GLUT has
// connected too: an X server (Xvfb) resets when its last client leaves, and a connection
// made during the reset fails.
using DisplayProbe = std::shared_ptr<void>;
DisplayProbe probe_display();

}  // namespace preview
