# The class view drawn: GLUT's window and main loop, the fixed-pipeline drawing of shapes,
# overlays and text, off-screen snapshots.
find_package(OpenGL REQUIRED)
find_package(GLUT REQUIRED)
find_package(X11 REQUIRED)
find_package(Freetype)  # optional: crisp Greek text; without it GLUT's stroke font is used

add_executable(walk-preview
  walk_preview.cpp
  window.cpp
  glut_keys.cpp
  gl_context.cpp
  snapshot.cpp
  video.cpp
  bench.cpp
  display_check.cpp
  shapes_draw.cpp
  ik_overlay.cpp
  text.cpp
  panels.cpp
  frame_draw.cpp
  offscreen.cpp
  png_writer.cpp
  drawing_gl.cpp
)
walk_layer(walk-preview preview/gl)
target_link_libraries(walk-preview PRIVATE walk_preview_logic walk_image_file GLUT::GLUT OpenGL::GL OpenGL::GLU
  X11::X11)
if(Freetype_FOUND)
  target_link_libraries(walk-preview PRIVATE Freetype::Freetype)
  target_compile_definitions(walk-preview PRIVATE WALK_PREVIEW_FREETYPE=1)
endif()
