# drogue_models: every physical model both formulations share.
add_library(drogue_models
  added_mass.cc
  added_mass_terms.cc
  aero_loads.cc
  aero_table.cc
  atmosphere.cc
  atmosphere_1976.cc
  automatic_step.cc
  case_models.cc
  gravity.cc
  inertia_check.cc
  environment.cc
  parachute_inflation.cc
  tether_spring.cc
  units.cc
  work_limits.cc
)
add_library(drogue::models ALIAS drogue_models)
set_target_properties(drogue_models PROPERTIES EXPORT_NAME models)
target_include_directories(drogue_models PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Ceres is used for its header-only ceres::Jet: its headers, without linking glog.
target_link_libraries(drogue_models PUBLIC Eigen3::Eigen drogue_ceres_headers)
target_compile_options(drogue_models PRIVATE ${DROGUE_WARNINGS})
