# The timeline as files for other tools and for people: CSV, JSON, BVH, plots, the gait
# report. Uses the model; knows nothing of lessons or command lines.
add_library(walk_io STATIC
  atomic_file.cpp
  process.cpp
  export.cpp
  bvh.cpp
  plot.cpp
  ruler.cpp
  drawing.cpp
  svg_writer.cpp
  gait_report.cpp
  gait_compare.cpp
  gait_lab_angles.cpp
  gait_norms.cpp
  gait_cycle.cpp
  gait_lab_score.cpp
  gait_lab_markers.cpp
  trc.cpp
  json_layout.cpp
  loadable_module.cpp
  progress.cpp
  interrupt.cpp
  standard_output.cpp
)
walk_layer(walk_io solver/io)
# The gait lab's normal data (data/norms/README.md), compiled in: walk-solve needs no data
# folder beside it.
walk_embed_text(walk_io kSchwartz2008Curves ${CMAKE_SOURCE_DIR}/data/norms/schwartz2008.csv
                solver/io/gait_norms.h)
walk_embed_text(walk_io kSchwartz2008Events
                ${CMAKE_SOURCE_DIR}/data/norms/schwartz2008-events.csv solver/io/gait_norms.h)
target_link_libraries(walk_io PUBLIC walk_model fmt::fmt nlohmann_json::nlohmann_json
                      PRIVATE ${CMAKE_DL_LIBS})

# PNG plots: the plot's SVG rendered by librsvg into cairo's PNG (plot_png.h), so the two
# files are one drawing. librsvg brings glib and pango, ~60 ms of start-up, so it lives in
# a module, walk_svg_png.so beside the programs, that walk_plot_png dlopens only for a .png
# plot; without librsvg and cairo --plot writes SVG only.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(RSVG QUIET IMPORTED_TARGET librsvg-2.0)
  pkg_check_modules(CAIRO QUIET IMPORTED_TARGET cairo)
endif()
if(RSVG_FOUND AND CAIRO_FOUND)
  add_library(walk_svg_png MODULE svg_png_module.cpp)
  target_include_directories(walk_svg_png PRIVATE
                             $<TARGET_PROPERTY:walk_io,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(walk_svg_png PRIVATE PkgConfig::RSVG PkgConfig::CAIRO)
  set_target_properties(walk_svg_png PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
  add_library(walk_plot_png STATIC plot_png.cpp)
  target_link_libraries(walk_plot_png PUBLIC walk_io)
  add_dependencies(walk_plot_png walk_svg_png)
endif()

# Image files (image_file.h): walk-render's and walk-preview's, checked on the way to disk;
# PNG encoded and decoded by libspng (EXR is OpenEXR's, in walk-render's module).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
add_library(walk_image_file STATIC image_file.cpp)
target_link_libraries(walk_image_file PUBLIC walk_io PRIVATE PkgConfig::SPNG)
