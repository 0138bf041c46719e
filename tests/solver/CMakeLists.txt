# Every tests/solver/*_test.cpp is one unit's tests; they share one binary so the build
# stays quick. Each TEST_CASE is its own ctest test (catch_discover_tests).
file(GLOB SOLVER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
walk_add_test(solver_tests SOURCES ${SOLVER_TEST_SOURCES} LIBS walk_solver)
# The CLI tests run the real walk-solve.
add_dependencies(solver_tests walk-solve)
target_compile_definitions(solver_tests PRIVATE WALK_SOLVE="$<TARGET_FILE:walk-solve>")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake)
endif()
