#include "preview/gl/glut_keys.h"

#include <GL/freeglut.h>

namespace preview {

std::string key_name_of_char(unsigned char key) {
  if (key == ' ') return "space";
  if (key == 27) return "esc";
  if (key == '\t') return "tab";
  if (key == '\r' || key == '\n') return "enter";
  if (key == 8 || key == 127) return "backspace";
  return std::string(1, static_cast<char>(key));
}

std::string key_name_of_special(int key) {
  switch (key) {
    case GLUT_KEY_LEFT:
      return "left";
    case GLUT_KEY_RIGHT:
      return "right";
    case GLUT_KEY_UP:
      return "up";
    case GLUT_KEY_DOWN:
      return "down";
    case GLUT_KEY_HOME:
      return "home";
    case GLUT_KEY_END:
      return "end";
    case GLUT_KEY_PAGE_UP:
      return "pageup";
    case GLUT_KEY_PAGE_DOWN:
      return "pagedown";
    default:
      break;
  }
  if (key >= GLUT_KEY_F1 && key <= GLUT_KEY_F12) return "f" + std::to_string(key - GLUT_KEY_F1 + 1);
  return "";
}

}  // namespace preview
