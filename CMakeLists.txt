cmake_minimum_required(VERSION 3.20)
project(walkcycle VERSION 0.1 LANGUAGES CXX)

# One build for the whole product: solver (+ walk-solve), raytrace (+ walk-render),
# preview (walk-preview), tests and benchmarks. Release by default: the renderer is the
# product, and a Debug path tracer is too slow to judge anything by.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(WALK_BUILD_TESTS "Build the Catch2 test suite" ON)
option(WALK_BUILD_RENDER "Build raytrace/ and walk-render (Embree, OpenEXR)" ON)
option(WALK_BUILD_PREVIEW "Build preview/ and walk-preview (freeglut, OpenGL)" ON)
option(WALK_BUILD_BENCH "Build the benchmarks (Google Benchmark)" ON)
option(WALK_WERROR "Treat compiler warnings as errors (scripts/test.sh turns it on)" OFF)
option(WALK_SANITIZE "Build everything with AddressSanitizer and UBSan (scripts/sanitize.sh)" OFF)
option(WALK_FUZZ "Build the libFuzzer harnesses of tests/fuzz/ (clang only; scripts/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# GCC 12 warns -Wrestrict inside libstdc++ for plain std::string concatenation at -O2/-O3
# (GCC bug 105329, fixed in 13): a false positive that would bury real warnings.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(WALK_WERROR)
  add_compile_options(-Werror)
endif()

# Any error stops the program (-fno-sanitize-recover), so ctest sees it as a failed test.
# GCC's -fsanitize=undefined leaves out float-cast-overflow (clang's includes it): a double
# out of int's range cast to int is how a reader turns a huge number into a wrong one.
set(WALK_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
if(WALK_SANITIZE)
  add_compile_options(${WALK_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()
if(WALK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "WALK_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every library gets libFuzzer's coverage counters, so it sees inside the readers; only
  # the harnesses link its main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link ${WALK_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/WalkLayers.cmake)
include(cmake/WalkEmbedText.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
# Debian's toml++ is a compiled library, out of the sanitizers' and libFuzzer's sight; the
# instrumented builds compile its parser into the lesson loader instead (header-only mode).
if(WALK_SANITIZE OR WALK_FUZZ)
  set_target_properties(tomlplusplus::tomlplusplus PROPERTIES
                        INTERFACE_COMPILE_OPTIONS "-DTOML_HEADER_ONLY=1")
endif()
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(solver)
if(WALK_BUILD_RENDER)
  add_subdirectory(raytrace)
endif()
if(WALK_BUILD_PREVIEW)
  add_subdirectory(preview)
endif()
if(WALK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
