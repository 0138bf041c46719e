# The course: lesson files (TOML), the probe language of their worked examples, the checks
# against the solver, the MathML and the printable handout.
add_library(walk_course STATIC
  lesson.cpp
  probe.cpp
  lesson_check.cpp
  handout.cpp
)
walk_layer(walk_course solver/course)
target_link_libraries(walk_course PUBLIC walk_io PRIVATE tomlplusplus::tomlplusplus)
