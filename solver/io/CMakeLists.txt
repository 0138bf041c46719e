# The timeline as files for other tools and for people: CSV, JSON, BVH, plots, the gait
# report. Uses the model; knows nothing of lessons or command lines.
add_library(walk_io STATIC
  atomic_file.cpp
  xml.cpp
  export.cpp
  bvh.cpp
  plot.cpp
  gait_report.cpp
)
walk_layer(walk_io solver/io)
target_link_libraries(walk_io PUBLIC walk_model)

# PNG plots go through FreeType (the labels) and libpng, in a library of their own so
# walk_io stays free of image libraries; without them --plot writes SVG only. (Not
# OpenImageIO: its ~250 shared libraries cost walk-solve a second of start-up every run.)
find_package(PNG QUIET)
find_package(Freetype QUIET)
if(PNG_FOUND AND FREETYPE_FOUND)
  add_library(walk_plot_png STATIC plot_png.cpp)
  target_link_libraries(walk_plot_png PUBLIC walk_io PRIVATE PNG::PNG Freetype::Freetype)
endif()
