# walk-render, the program around the engine: its options and jobs, the four drivers, the
# walk as a scene, the scene file, image files (OpenImageIO) and video (ffmpeg).
find_package(OpenImageIO REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(walk_render_app STATIC
  palette.cpp
  walk_scene.cpp
  scene_json.cpp
  image_io.cpp
  options.cpp
  progress.cpp
  interrupt.cpp
  video.cpp
  job.cpp
  still.cpp
  turntable.cpp
  sequence.cpp
  strip.cpp
  run.cpp
  bench.cpp
)
walk_layer(walk_render_app raytrace/app)
target_link_libraries(walk_render_app PUBLIC walk_raytrace walk_cli
                      PRIVATE walk_image_file OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)

add_executable(walk-render walk_render.cpp)
target_link_libraries(walk-render PRIVATE walk_render_app)
