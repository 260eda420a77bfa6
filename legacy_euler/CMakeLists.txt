# drogue_legacy_euler: the 1974 program's Euler-angle equations, PIVERT, RK4 and freeze.
add_library(drogue_legacy_euler
  equations_of_motion.cc
  legacy_model.cc
  simulation.cc
  subr.cc
)
add_library(drogue::legacy_euler ALIAS drogue_legacy_euler)
set_target_properties(drogue_legacy_euler PROPERTIES EXPORT_NAME legacy_euler)
target_link_libraries(drogue_legacy_euler PUBLIC drogue::models drogue::output)
target_compile_options(drogue_legacy_euler PRIVATE ${DROGUE_WARNINGS})
