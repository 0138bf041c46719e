// GLUT's key codes as the class view's key names (preview/keys.h): the window's keyboard
// callbacks are the only place GLUT's codes are known.
#pragma once

#include <string>

namespace preview {

// An ASCII key ("space", "esc", "tab", "enter", "backspace", or the character itself).
std::string key_name_of_char(unsigned char key);
// A special key (GLUT_KEY_*): "left", "home", "pageup", "f1" ...; "" for one with no name.
std::string key_name_of_special(int key);

}  // namespace preview
