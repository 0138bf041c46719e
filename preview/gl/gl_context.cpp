#include "preview/gl/gl_context.h"

#include <GL/freeglut.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace preview {

namespace {
void glut_error(const char* format, va_list args) {
  std::fprintf(stderr, "walk-preview: OpenGL window failed: ");
  std::vfprintf(stderr, format, args);
  std::fprintf(stderr, "\n");
  std::exit(2);
}
void glut_warning(const char*, va_list) {}  // warnings would clutter the one-line contract
}  // namespace

void open_gl_window(const char* argv0, int width, int height, const std::string& title) {
  int argc = 1;
  char* argv[] = {const_cast<char*>(argv0), nullptr};
  glutInitErrorFunc(glut_error);
  glutInitWarningFunc(glut_warning);
  glutInit(&argc, argv);
  glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH);
  glutInitWindowSize(width, height);
  glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  glutCreateWindow(title.c_str());
}

std::string gl_renderer_name() {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return name ? name : "unknown";
}

}  // namespace preview
