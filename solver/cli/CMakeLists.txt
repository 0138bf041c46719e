# The command lines: the walk options all three programs share (parsed once, here), the
# lesson command, and walk-solve itself.
add_library(walk_cli STATIC
  walk_options.cpp
  option_checks.cpp
  output_set.cpp
  solve_options.cpp
  lesson_command.cpp
)
walk_layer(walk_cli solver/cli)
target_link_libraries(walk_cli PUBLIC walk_course CLI11::CLI11)

add_executable(walk-solve walk_solve.cpp)
target_link_libraries(walk-solve PRIVATE walk_cli)
if(TARGET walk_plot_png)
  target_link_libraries(walk-solve PRIVATE walk_plot_png)
  target_compile_definitions(walk-solve PRIVATE WALK_HAVE_PNG_PLOT)
endif()
