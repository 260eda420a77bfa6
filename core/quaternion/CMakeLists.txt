# drogue_quaternion: the 1974 pair in the Newton-Euler formulation with unit quaternions: its
# model from a Case, its run loop and Jacobians, on the multibody engine.
add_library(drogue_quaternion
  linearization.cc
  pair_rows.cc
  quaternion_jacobian.cc
  quaternion_model.cc
  quaternion_simulation.cc
)
add_library(drogue::quaternion ALIAS drogue_quaternion)
set_target_properties(drogue_quaternion PROPERTIES EXPORT_NAME quaternion)
target_link_libraries(drogue_quaternion PUBLIC drogue::models drogue::output drogue::numerics drogue::multibody drogue::sequence)
target_compile_options(drogue_quaternion PRIVATE ${DROGUE_WARNINGS})
