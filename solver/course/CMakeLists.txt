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

# The handout's page and stylesheet are files here, compiled into the library, so walk-solve
# writes a handout without the source tree. An edited file regenerates its .cpp.
function(walk_embed_text target name input)
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded/${name}.cpp)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DNAME=${name} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/${input}
            -DOUTPUT=${output} -DHEADER=solver/course/handout_template.h
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${input} embed_text.cmake
    COMMENT "Embedding solver/course/${input}"
    VERBATIM)
  target_sources(${target} PRIVATE ${output})
endfunction()
walk_embed_text(walk_course kHandoutHtml handout.html)
walk_embed_text(walk_course kHandoutCss handout.css)
