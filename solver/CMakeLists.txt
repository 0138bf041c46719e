# The solver, one library a layer; each may use only the layers below it:
#   base    what every layer needs to speak to a user: input errors, enum tables, UTF-8,
#           numbers as text, XML escaping, text tables (the standard library and fmt)
#   model   the seed's walk: figures, parameters, IK, the fall, the four states, the state
#           machine, the timeline, the shapes (Eigen only)
#   io      the timeline as files: CSV, JSON, BVH, plots, the gait report
#   course  the lessons: their files, probes, checks, the handout
#   cli     the walk options every program shares, and walk-solve
add_subdirectory(base)
add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(course)
add_subdirectory(cli)

# walk-solve-bench: IK step and whole-walk throughput against Eigen and KDL baselines.
if(WALK_BUILD_BENCH)
  find_package(benchmark QUIET)
  find_package(orocos_kdl QUIET)
  if(benchmark_FOUND)
    add_executable(walk-solve-bench bench/ik_bench.cpp)
    target_link_libraries(walk-solve-bench PRIVATE walk_model benchmark::benchmark)
    if(orocos_kdl_FOUND)
      target_compile_definitions(walk-solve-bench PRIVATE WALK_HAVE_KDL)
      target_include_directories(walk-solve-bench PRIVATE ${orocos_kdl_INCLUDE_DIRS})
      target_link_libraries(walk-solve-bench PRIVATE ${orocos_kdl_LIBRARIES})
    endif()
  endif()
endif()
