# walk-preview, the class view. preview/ is its logic (session, player, keys, camera, HUD
# text, status, the render launcher), a library tests use without a display;
# preview/gl/ draws it with OpenGL and runs the window.
find_package(glm REQUIRED)

add_library(walk_preview_logic STATIC
  session.cpp
  session_file.cpp
  player.cpp
  keys.cpp
  controller.cpp
  camera.cpp
  hud_text.cpp
  lesson_panel.cpp
  status_json.cpp
  options.cpp
  render_launcher.cpp
  palette.cpp
  glyphs.cpp
  text_wrap.cpp
  param_panel.cpp
  screen_layout.cpp
  stipple.cpp
  angle_plot.cpp
  side_marks.cpp
  onion.cpp
  overlay_labels.cpp
)
walk_layer(walk_preview_logic preview)
target_link_libraries(walk_preview_logic PUBLIC walk_cli glm::glm fmt::fmt)

add_subdirectory(gl)
