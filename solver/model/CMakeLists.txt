# The seed's model, as a student reads it: Eigen and the standard library, nothing else.
add_library(walk_model STATIC
  figure.cpp
  params.cpp
  pseudo_inverse.cpp
  ik.cpp
  fall.cpp
  pose.cpp
  timeline.cpp
  state.cpp
  state1_rest.cpp
  state2_lift.cpp
  state3_step.cpp
  state4_pullup.cpp
  arm_swing.cpp
  ground.cpp
  natural_timing.cpp
  natural_gait.cpp
  state_machine.cpp
  shapes.cpp
  palette.cpp
)
walk_layer(walk_model solver/model)
target_link_libraries(walk_model PUBLIC walk_base Eigen3::Eigen)
