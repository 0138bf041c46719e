# The path tracer's tests: analytic checks of the light transport (white furnace, known
# radiance, the three light strategies, convergence), Embree's geometry against exact
# intersections, determinism, motion blur, the CLI (sharding, bad input), reading a dumped
# scene back (--scene), and the strip's choice of poses.
walk_add_test(test_raytrace_transport SOURCES test_furnace.cpp test_analytic.cpp test_strategies.cpp test_sky.cpp LIBS walk_raytrace)
walk_add_test(test_raytrace_geometry SOURCES test_embree_hits.cpp test_motion_blur.cpp LIBS walk_raytrace)
walk_add_test(test_raytrace_determinism SOURCES test_determinism.cpp test_sampler.cpp LIBS walk_raytrace)
walk_add_test(test_raytrace_cli SOURCES test_cli.cpp LIBS walk_raytrace)
add_dependencies(test_raytrace_cli walk-render)
walk_add_test(test_raytrace_scene_json SOURCES test_scene_json.cpp LIBS walk_raytrace)
add_dependencies(test_raytrace_scene_json walk-render)
walk_add_test(test_raytrace_strip SOURCES test_strip.cpp LIBS walk_raytrace)
