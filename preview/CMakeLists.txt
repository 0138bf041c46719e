# walk-preview: the class view. The pure logic (session, player, keys, camera, HUD text,
# status) is a library of its own so tests can use it without a GL context.
find_package(OpenGL REQUIRED)
find_package(GLUT REQUIRED)
find_package(glm REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(X11 REQUIRED)
find_package(Freetype)  # optional: crisp Greek text; without it GLUT's stroke font is used

add_library(walk_preview_logic STATIC
  session.cpp
  player.cpp
  keys.cpp
  controller.cpp
  camera.cpp
  hud_text.cpp
  lesson_panel.cpp
  status_json.cpp
  options.cpp
)
target_include_directories(walk_preview_logic PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(walk_preview_logic PUBLIC walk_solver glm::glm PRIVATE CLI11::CLI11)

add_executable(walk-preview
  main.cpp
  window.cpp
  gl_context.cpp
  snapshot.cpp
  bench.cpp
  display_check.cpp
  palette.cpp
  shapes_draw.cpp
  ik_overlay.cpp
  text.cpp
  panels.cpp
  frame_draw.cpp
  offscreen.cpp
  png_writer.cpp
  render_launcher.cpp
)
target_link_libraries(walk-preview PRIVATE walk_preview_logic GLUT::GLUT OpenGL::GL OpenGL::GLU
  OpenImageIO::OpenImageIO X11::X11)
if(Freetype_FOUND)
  target_link_libraries(walk-preview PRIVATE Freetype::Freetype)
  target_compile_definitions(walk-preview PRIVATE WALK_PREVIEW_FREETYPE=1)
endif()
