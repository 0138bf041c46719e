# walk-render, the program around the engine: its options and jobs, the four drivers, the
# walk as a scene, the scene file, image files (PNG here, OpenEXR) and video (ffmpeg).
# OpenEXR lives in a module, walk_image_codec.so beside the programs, that image_io.cpp
# dlopens only for an EXR: a still written as PNG never loads it.
find_package(OpenEXR CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Freetype REQUIRED)  # the strip's captions (text_raster.h)

add_library(walk_render_app STATIC
  palette.cpp
  walk_scene.cpp
  scene_json.cpp
  image_io.cpp
  options.cpp
  video.cpp
  job.cpp
  drivers.cpp
  frame_check.cpp
  still.cpp
  turntable.cpp
  sequence.cpp
  strip.cpp
  plate.cpp
  text_raster.cpp
  run.cpp
  bench.cpp
)
walk_layer(walk_render_app raytrace/app)
target_link_libraries(walk_render_app PUBLIC walk_raytrace walk_cli walk_image_file
                      PRIVATE nlohmann_json::nlohmann_json Freetype::Freetype)

add_library(walk_image_codec MODULE image_codec_module.cpp)
target_include_directories(walk_image_codec PRIVATE
                           $<TARGET_PROPERTY:walk_render_app,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(walk_image_codec PRIVATE OpenEXR::OpenEXR)
set_target_properties(walk_image_codec PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
add_dependencies(walk_render_app walk_image_codec)

add_executable(walk-render walk_render.cpp)
target_link_libraries(walk-render PRIVATE walk_render_app)
if(WALK_RAYTRACE_LTO)
  target_link_options(walk-render PRIVATE -flto=auto)  # see raytrace/CMakeLists.txt
endif()
