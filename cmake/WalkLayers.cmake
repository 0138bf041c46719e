# The layers as link rules. No target sees the repo root: each library publishes only the
# headers of its own folder (symlinked into build/layers/<target>/<folder>/), so a file can
# include a header only from its own layer or from a layer its target links. A model file
# that includes "solver/io/csv.h" fails to compile: the header is simply not there for it.
#
# walk_layer(TARGET FOLDER): TARGET publishes FOLDER's headers (FOLDER relative to the root).
function(walk_layer target folder)
  set(stage ${CMAKE_BINARY_DIR}/layers/${target})
  file(REMOVE_RECURSE ${stage})
  file(MAKE_DIRECTORY ${stage}/${folder})
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${folder}/*.h)
  foreach(header ${headers})
    get_filename_component(name ${header} NAME)
    file(CREATE_LINK ${header} ${stage}/${folder}/${name} SYMBOLIC)
  endforeach()
  target_include_directories(${target} PUBLIC ${stage})
endfunction()
