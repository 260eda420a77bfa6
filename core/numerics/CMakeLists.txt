# drogue_numerics: integrators (RK4 on a schedule, DP5(4) with dense output and events),
# header-only templates.
add_library(drogue_numerics INTERFACE)
add_library(drogue::numerics ALIAS drogue_numerics)
set_target_properties(drogue_numerics PROPERTIES EXPORT_NAME numerics)
target_include_directories(drogue_numerics INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# models: error.h, the RunError a step underflow throws.
target_link_libraries(drogue_numerics INTERFACE Eigen3::Eigen drogue::models)
