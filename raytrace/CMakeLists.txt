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

add_subdirectory(app)
