// Opens the GLUT window whose OpenGL context everything draws with. GLUT's own fatal
// errors become one line and exit status 2, like every other bad start.
#pragma once

#include <string>

namespace preview {

// Call once, after display_available(). `argv0` names the program in messages.
void open_gl_window(const char* argv0, int width, int height, const std::string& title);

// The OpenGL renderer's name, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
std::string gl_renderer_name();

}  // namespace preview
