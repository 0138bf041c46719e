#include "preview/gl/display_check.h"

#include <X11/Xlib.h>
#include <unistd.h>

#include <cstdlib>

namespace preview {

DisplayProbe probe_display() {
  // A few tries: a display that exists may be between two clients' reset (see the header).
  for (int attempt = 0; attempt < 5; ++attempt) {
    if (Display* display = XOpenDisplay(nullptr)) {
      return DisplayProbe(display, [](void* d) { XCloseDisplay(static_cast<Display*>(d)); });
    }
    if (!getenv("DISPLAY")) break;  // nothing to wait for
    usleep(100000);
  }
  return nullptr;
}

}  // namespace preview
