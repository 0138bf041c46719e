# The tests mirror the source folders: tests/solver/model/ tests solver/model/, and so on,
# one *_test.cpp per unit. Each folder is one test binary (quicker to build than one a
# unit); every TEST_CASE is its own ctest test, named "<binary>:<case>".
find_package(Catch2 2 REQUIRED)
include(Catch)

# The one Catch2 main every test binary shares, and the helpers in tests/support/.
add_library(walk_test_support STATIC support/catch_main.cpp)
walk_layer(walk_test_support tests/support)
target_link_libraries(walk_test_support PUBLIC Catch2::Catch2)

# walk_add_tests(NAME FOLDER LIBS ...): FOLDER's *_test.cpp as one binary, linked with LIBS.
function(walk_add_tests name folder)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE walk_test_support ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    WALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}" WALK_BINARY_DIR="${CMAKE_BINARY_DIR}"
    WALK_SOLVE="$<TARGET_FILE:walk-solve>")
  add_dependencies(${name} walk-solve)
  # A case that skipped for a missing tool exits 77 (tests/support/tool_check.h): "Skipped".
  # --warn NoTests: a case whose name ctest mangled (CMake cuts a name at ';') matches
  # nothing, and Catch would pass it without running a line; this way it fails.
  catch_discover_tests(${name} TEST_PREFIX "${name}:" EXTRA_ARGS --warn NoTests
                       PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77)
endfunction()

walk_add_tests(base_tests solver/base LIBS walk_base)
walk_add_tests(model_tests solver/model LIBS walk_model)
walk_add_tests(io_tests solver/io LIBS walk_io)
if(TARGET walk_image_file)  # image_file_test.cpp: only a build with walk-render has the unit
  target_link_libraries(io_tests PRIVATE walk_image_file)
  target_compile_definitions(io_tests PRIVATE WALK_HAVE_IMAGE_FILE=1)
endif()
# course_tests registers, at start-up, one test case per lesson file ("lesson X loads") and
# one per worked example ("example X/ID"), so ctest counts every worked example; a changed
# lesson rebuilds the binary, and so re-lists its examples.
walk_add_tests(course_tests solver/course LIBS walk_course)
file(GLOB LESSON_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lessons/*.toml)
set_source_files_properties(solver/course/lessons_test.cpp PROPERTIES OBJECT_DEPENDS "${LESSON_FILES}")
walk_add_tests(cli_tests solver/cli LIBS walk_cli)

if(WALK_BUILD_RENDER)
  # The engine's tests; determinism renders walk-coloured scenes, so they see the app too.
  walk_add_tests(raytrace_tests raytrace LIBS walk_render_app)
  walk_add_tests(render_app_tests raytrace/app LIBS walk_render_app)
  add_dependencies(render_app_tests walk-render)
  add_dependencies(io_tests walk-render)  # atomic_file_cli_test writes through every program
endif()
if(WALK_BUILD_RENDER)
  # The render farm's recipes end to end (tests/farm/): a one-node Slurm cluster the test
  # starts itself (root, slurm-wlm, munge), and GNU parallel over shards. Each says why and
  # exits 77 (Skipped) where it cannot run; under WALK_REQUIRE_TOOLS=1 a missing tool
  # fails it. They take turns: each wants both cores for its timing.
  foreach(farm slurm parallel)
    add_test(NAME farm:${farm}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/farm/${farm}_test.sh
                     $<TARGET_FILE:walk-render> $<TARGET_FILE:walk-solve> ${CMAKE_SOURCE_DIR})
    set_tests_properties(farm:${farm} PROPERTIES LABELS farm SKIP_RETURN_CODE 77 TIMEOUT 300
                         RESOURCE_LOCK walk_farm)
  endforeach()
endif()
if(WALK_BUILD_PREVIEW)
  walk_add_tests(preview_tests preview LIBS walk_preview_logic)
  walk_add_tests(preview_gl_tests preview/gl LIBS walk_image_file walk_preview_logic)
  add_dependencies(preview_gl_tests walk-preview)
  add_dependencies(io_tests walk-preview)
endif()

# The layout: the include rules read from the sources, and the build itself refusing a
# model file that includes an I/O header (and the engine one that includes the model).
walk_add_tests(layout_tests layout)
# walk_layer_probe(NAME SOURCE LIB [MISSING HEADER]): SOURCE compiled against LIB alone must
# compile, or with MISSING must fail because HEADER is not found (gcc: "HEADER: No such file
# or directory", clang: "'HEADER' file not found"), not for any other compile error. The
# probes build in the build folder itself, so they take turns (RESOURCE_LOCK).
function(walk_layer_probe name source lib)
  cmake_parse_arguments(P "" "MISSING" "" ${ARGN})
  add_library(${name} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${name} PRIVATE ${lib})
  if(P_MISSING)
    string(REGEX REPLACE "([.+])" "\\\\\\1" header "${P_MISSING}")
    add_test(NAME layout:${name}
             COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=${name}
                     "-DEXPECT=${header}'?:? (No such file or directory|file not found)"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/layout/expect_compile_error.cmake)
  else()
    add_test(NAME layout:${name}
             COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${name})
  endif()
  set_tests_properties(layout:${name} PROPERTIES RESOURCE_LOCK walk_build_folder)
endfunction()
walk_layer_probe(probe_model_includes_model layout/probes/model_includes_model.cpp walk_model)
walk_layer_probe(probe_model_includes_io layout/probes/model_includes_io.cpp walk_model
                 MISSING solver/io/export.h)
if(WALK_BUILD_RENDER)
  walk_layer_probe(probe_engine_includes_model layout/probes/engine_includes_model.cpp
                   walk_raytrace MISSING solver/model/timeline.h)
endif()
# The check of the check: a probe that fails to compile for another reason (though its
# error names solver/io/export.h) is not taken for the missing header.
walk_layer_probe(probe_check_of_the_check layout/probes/model_fails_otherwise.cpp walk_model
                 MISSING solver/io/export.h)
set_tests_properties(layout:probe_check_of_the_check PROPERTIES
                     PASS_REGULAR_EXPRESSION "failed to compile, but not with the expected error")

# Every saved fuzzer finding (tests/fuzz/regressions/<harness>/*) through its reader, in the
# normal build; the libFuzzer harnesses themselves only with WALK_FUZZ (scripts/fuzz.sh).
add_subdirectory(fuzz)
walk_add_tests(fuzz_regression_tests fuzz LIBS walk_fuzz_readers)
# A new finding re-lists the tests (each file is its own case, registered at start-up).
file(GLOB_RECURSE FUZZ_FINDINGS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/*)
set_source_files_properties(fuzz/regressions_test.cpp PROPERTIES OBJECT_DEPENDS "${FUZZ_FINDINGS}")
