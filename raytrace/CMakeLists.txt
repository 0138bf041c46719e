# The path tracer: Embree 3 for rays, TBB for tiles, OpenImageIO for files, GLM for the
# small vector maths. The library is everything but main(), so the tests link it.
find_package(embree 3 REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)
find_package(nlohmann_json 3 REQUIRED)  # --scene: reading a dumped scene back

add_library(walk_raytrace STATIC
  math.cpp
  sampler.cpp
  distribution.cpp
  microfacet.cpp
  bsdf.cpp
  sky.cpp
  lights.cpp
  motion.cpp
  scene.cpp
  camera.cpp
  integrator.cpp
  filter.cpp
  renderer.cpp
  tonemap.cpp
  image_io.cpp
  palette.cpp
  walk_scene.cpp
  scene_json.cpp
  options.cpp
  progress.cpp
  interrupt.cpp
  video.cpp
  drivers.cpp
  bench.cpp
)
target_include_directories(walk_raytrace PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(walk_raytrace PUBLIC GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(walk_raytrace PUBLIC walk_solver embree TBB::tbb glm::glm
                      PRIVATE OpenImageIO::OpenImageIO CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(walk-render main.cpp)
target_link_libraries(walk-render PRIVATE walk_raytrace)
