# The solver: figures, IK, the fall, the four states, the state machine, the timeline,
# shapes, exports and lessons. Links no graphics.
add_library(walk_solver STATIC
  input_error.cpp
  figure.cpp
  params.cpp
  pseudo_inverse.cpp
  ik.cpp
  fall.cpp
  pose.cpp
  timeline.cpp
  states.cpp
  walk.cpp
  shapes.cpp
  export.cpp
  export_bvh.cpp
  plot.cpp
  gait_report.cpp
  cli_walk.cpp
  lesson.cpp
  probe.cpp
  lesson_check.cpp
  lesson_command.cpp
  handout.cpp
)
target_include_directories(walk_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(walk_solver PUBLIC Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus CLI11::CLI11)

add_executable(walk-solve walk_solve.cpp)
target_link_libraries(walk-solve PRIVATE walk_solver CLI11::CLI11)

# PNG plots go through FreeType (the labels) and libpng, in a library of their own so
# walk_solver stays free of image libraries; without them --plot writes SVG only. (Not
# OpenImageIO: its ~250 shared libraries cost walk-solve a second of start-up every run.)
find_package(PNG QUIET)
find_package(Freetype QUIET)
if(PNG_FOUND AND FREETYPE_FOUND)
  add_library(walk_plot_png STATIC plot_png.cpp)
  target_link_libraries(walk_plot_png PUBLIC walk_solver PRIVATE PNG::PNG Freetype::Freetype)
  target_link_libraries(walk-solve PRIVATE walk_plot_png)
  target_compile_definitions(walk-solve PRIVATE WALK_HAVE_PNG_PLOT)
endif()

# walk-solve-bench: IK step and whole-walk throughput against Eigen and KDL baselines.
if(WALK_BUILD_BENCH)
  find_package(benchmark QUIET)
  find_package(orocos_kdl QUIET)
  if(benchmark_FOUND)
    add_executable(walk-solve-bench bench/ik_bench.cpp)
    target_link_libraries(walk-solve-bench PRIVATE walk_solver benchmark::benchmark)
    if(orocos_kdl_FOUND)
      target_compile_definitions(walk-solve-bench PRIVATE WALK_HAVE_KDL)
      target_include_directories(walk-solve-bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
      target_link_libraries(walk-solve-bench PRIVATE ${orocos_kdl_LIBRARIES})
    endif()
  endif()
endif()
