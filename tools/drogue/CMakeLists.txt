add_executable(drogue
  main.cc
  case_loading.cc
  compare_command.cc
  convert_command.cc
  linearize_command.cc
  run_command.cc
  run_summary.cc
)
target_link_libraries(drogue PRIVATE drogue::core drogue::legacy_euler CLI11::CLI11)
target_compile_options(drogue PRIVATE ${DROGUE_WARNINGS})
target_compile_definitions(drogue PRIVATE DROGUE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
