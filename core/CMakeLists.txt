# drogue_core: every physical model both formulations share, plus the quaternion formulation.
add_library(drogue_core
  # (sources, one per line; keep sorted)
  added_mass.cc
  aero_loads.cc
  aero_table.cc
  atmosphere.cc
  automatic_step.cc
  case_models.cc
  compare/compare_report.cc
  compare/divergence.cc
  compare/exact_reference.cc
  io/case_fields.cc
  io/deck.cc
  io/read_case.cc
  io/toml_case.cc
  io/text_report.cc
  io/trajectory_csv.cc
  output_schema.cc
  parachute_inflation.cc
  quaternion_jacobian.cc
  quaternion_model.cc
  quaternion_simulation.cc
  tether_spring.cc
  units.cc
)
add_library(drogue::core ALIAS drogue_core)
target_include_directories(drogue_core PUBLIC ${PROJECT_SOURCE_DIR})
# Ceres is used for its header-only ceres::Jet; include its headers without linking glog.
get_target_property(_ceres_inc Ceres::ceres INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(drogue_core SYSTEM PUBLIC ${_ceres_inc})
target_link_libraries(drogue_core PUBLIC Eigen3::Eigen tomlplusplus::tomlplusplus Boost::headers)
target_compile_options(drogue_core PRIVATE ${DROGUE_WARNINGS})
target_link_libraries(drogue_core PRIVATE nlohmann_json::nlohmann_json)  # compare reports
