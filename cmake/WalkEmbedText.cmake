# walk_embed_text(TARGET NAME INPUT HEADER): compiles INPUT's bytes into TARGET as
# `const std::string_view NAME` (declared in HEADER, an include path from the root), so
# that a program needs no source tree for its templates and data. INPUT is relative to the
# calling folder, or absolute; an edited INPUT regenerates its .cpp (embed_text.cmake).
function(walk_embed_text target name input header)
  get_filename_component(source ${input} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  file(RELATIVE_PATH shown ${CMAKE_SOURCE_DIR} ${source})
  set(output ${CMAKE_CURRENT_BINARY_DIR}/embedded/${name}.cpp)
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DNAME=${name} -DINPUT=${source} -DOUTPUT=${output}
            -DHEADER=${header} -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${source} ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding ${shown}"
    VERBATIM)
  target_sources(${target} PRIVATE ${output})
endfunction()
