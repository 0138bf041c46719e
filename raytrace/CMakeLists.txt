# The path tracer's engine: Embree 3 for rays, TBB for tiles, GLM for the small vector
# maths. It renders any SceneDesc and knows nothing of walks; raytrace/app/ turns walks
# into scenes and scenes into files.
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(glm REQUIRED)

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
  adaptive.cpp
  renderer.cpp
  tonemap.cpp
)
walk_layer(walk_raytrace raytrace)
target_compile_definitions(walk_raytrace PUBLIC GLM_ENABLE_EXPERIMENTAL)
target_link_libraries(walk_raytrace PUBLIC embree TBB::tbb glm::glm)

# The tracer's hot loop crosses files (the integrator calls the lights, the sky, its
# distributions, the BSDFs): link-time optimisation inlines across them, which took 4 %
# off a still's CPU with every image bit-identical. Fat objects keep ordinary machine code
# beside the compiler's intermediate form, so the tests link these objects as usual and
# only walk-render (raytrace/app) pays for the link-time pass. GCC only: Clang's fuzz
# build and the sanitizer build keep plain objects.
set(WALK_RAYTRACE_LTO OFF)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_BUILD_TYPE STREQUAL "Release"
   AND NOT WALK_SANITIZE)
  set(WALK_RAYTRACE_LTO ON)
  target_compile_options(walk_raytrace PRIVATE -flto=auto -ffat-lto-objects)
endif()

add_subdirectory(app)
