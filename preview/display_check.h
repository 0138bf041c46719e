// Whether an X display can be opened, asked before GLUT is (freeglut exits the process
// when it cannot open one).
#pragma once

namespace preview {

bool display_available();

}  // namespace preview
