# drogue_sequence: a recovery sequence in one run (issue 14): events that change a
# multibody::Model, their triggers located by DP5(4), and the chain of phases.
add_library(drogue_sequence
  apply_actions.cc
  drag_area_steps.cc
  load_peaks.cc
  phase_state.cc
  riser_reduction.cc
  sequence_runner.cc
  sequence_validation.cc
  sequence_work.cc
  triggers.cc
)
add_library(drogue::sequence ALIAS drogue_sequence)
set_target_properties(drogue_sequence PROPERTIES EXPORT_NAME sequence)
target_link_libraries(drogue_sequence PUBLIC drogue::multibody drogue::numerics)
target_compile_options(drogue_sequence PRIVATE ${DROGUE_WARNINGS})
# Boost.Math's headers only, not exported (no Boost target in the package's link interface).
target_include_directories(drogue_sequence SYSTEM PRIVATE ${Boost_INCLUDE_DIRS})
