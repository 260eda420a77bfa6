# The subcommands as a library, so tests link the units they test; main.cc stays short.
add_library(drogue_tools STATIC
  case_loading.cc
  compare_command.cc
  convert_command.cc
  exit_codes.cc
  interrupt_signals.cc
  linearize_command.cc
  output_directory.cc
  option_checks.cc
  plotting.cc
  run_command.cc
  run_summary.cc
  sequence_run.cc
  study_command.cc
  sweep_command.cc
  view_command.cc
  view_data.cc
  view_page.cc
)
add_library(drogue::tools ALIAS drogue_tools)
target_link_libraries(drogue_tools PUBLIC drogue::app drogue::compare drogue::sweep CLI11::CLI11
                      nlohmann_json::nlohmann_json)  # view_data.h: the viewer's JSON
target_compile_options(drogue_tools PRIVATE ${DROGUE_WARNINGS})
target_compile_definitions(drogue_tools PRIVATE DROGUE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts"
                           # template.html, viewer.js and node_modules/three (npm ci), read by
                           # drogue view at run time as the plot scripts are
                           DROGUE_VIEWER_DIR="${PROJECT_SOURCE_DIR}/tools/viewer")

add_executable(drogue main.cc)
target_link_libraries(drogue PRIVATE drogue::tools)
target_compile_options(drogue PRIVATE ${DROGUE_WARNINGS})
