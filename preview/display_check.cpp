#include "preview/display_check.h"

#include <X11/Xlib.h>

namespace preview {

bool display_available() {
  Display* display = XOpenDisplay(nullptr);
  if (!display) return false;
  XCloseDisplay(display);
  return true;
}

}  // namespace preview
