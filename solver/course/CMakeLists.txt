# The course: lesson files (TOML), the probe language of their worked examples, the checks
# against the solver, the MathML and the printable handout.
add_library(walk_course STATIC
  lesson.cpp
  lesson_text.cpp
  probe.cpp
  lesson_check.cpp
  mathml.cpp
  page_template.cpp
  handout.cpp
  handout_figures.cpp
)
walk_layer(walk_course solver/course)
target_link_libraries(walk_course PUBLIC walk_io PRIVATE tomlplusplus::tomlplusplus)

# The handout's page and stylesheet are files here, compiled into the library
# (cmake/WalkEmbedText.cmake), so walk-solve writes a handout without the source tree.
walk_embed_text(walk_course kHandoutHtml handout.html solver/course/handout_template.h)
walk_embed_text(walk_course kHandoutCss handout.css solver/course/handout_template.h)
