# The course's tests. lessons_tests registers, at start-up, one Catch2 test case per lesson
# file ("lesson X loads") and one per worked example ("example X/ID"), so that ctest counts
# every worked example; the rest are ordinary TEST_CASEs (a wrong value is caught, bad files
# get one-line errors, the course covers every equation, the handout is written).
file(GLOB LESSON_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lessons/*.toml)
walk_add_test(lessons_tests SOURCES lessons_test.cpp lesson_errors_test.cpp handout_test.cpp
              LIBS walk_solver)
# A changed lesson rebuilds the binary, and so re-lists its examples for ctest.
set_source_files_properties(lessons_test.cpp PROPERTIES OBJECT_DEPENDS "${LESSON_FILES}")
add_dependencies(lessons_tests walk-solve)
target_compile_definitions(lessons_tests PRIVATE WALK_SOLVE="$<TARGET_FILE:walk-solve>")
