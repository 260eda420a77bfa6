# The subcommands as a library, so tests link the units they test; main.cc stays short.
add_library(drogue_tools STATIC
  case_loading.cc
  compare_command.cc
  convert_command.cc
  exit_codes.cc
  linearize_command.cc
  output_directory.cc
  option_checks.cc
  plotting.cc
  run_command.cc
  run_summary.cc
  study_command.cc
  sweep_command.cc
)
add_library(drogue::tools ALIAS drogue_tools)
target_link_libraries(drogue_tools PUBLIC drogue::compare drogue::sweep CLI11::CLI11)
target_compile_options(drogue_tools PRIVATE ${DROGUE_WARNINGS})
target_compile_definitions(drogue_tools PRIVATE DROGUE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")

add_executable(drogue main.cc)
target_link_libraries(drogue PRIVATE drogue::tools)
target_compile_options(drogue PRIVATE ${DROGUE_WARNINGS})
