find_package(Catch2 2 REQUIRED)
include(Catch)

# The one Catch2 main every test binary shares.
add_library(walk_catch_main STATIC catch_main.cpp)
target_link_libraries(walk_catch_main PUBLIC Catch2::Catch2)

# walk_add_test(NAME SOURCES... LIBS ...): one test binary, its cases registered with ctest.
function(walk_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE walk_catch_main ${T_LIBS})
  target_compile_definitions(${name} PRIVATE
    WALK_SOURCE_DIR="${CMAKE_SOURCE_DIR}" WALK_BINARY_DIR="${CMAKE_BINARY_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}:" PROPERTIES TIMEOUT 600)
endfunction()

# Each room's tests, where the room is built (raytrace and preview can be switched off).
set(WALK_TEST_PARTS solver lessons)
if(WALK_BUILD_RENDER)
  list(APPEND WALK_TEST_PARTS raytrace)
endif()
if(WALK_BUILD_PREVIEW)
  list(APPEND WALK_TEST_PARTS preview)
endif()
foreach(part ${WALK_TEST_PARTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
