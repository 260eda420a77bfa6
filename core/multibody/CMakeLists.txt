# drogue_multibody: a tree of rigid bodies and point masses joined by tension-only links
# (issue 14): the model types, its validation, riser expansion and the equations of motion,
# with the 1974 pair's laws (case_1974_laws.h) that every quaternion pair run composes.
add_library(drogue_multibody
  canopy_1974_schedule.cc
  canopy_inflation.cc
  case_1974_run.cc
  model_validation.cc
  multibody_system.cc
  riser.cc
  stable_step.cc
)
add_library(drogue::multibody ALIAS drogue_multibody)
set_target_properties(drogue_multibody PROPERTIES EXPORT_NAME multibody)
target_link_libraries(drogue_multibody PUBLIC drogue::models drogue::numerics)
target_compile_options(drogue_multibody PRIVATE ${DROGUE_WARNINGS})
