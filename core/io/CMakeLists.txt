# drogue_io: 1974 card decks, TOML cases, CSV and text outputs. The TOML library is PRIVATE:
# no public header needs it.
add_library(drogue_io
  case_fields.cc
  case_relations.cc
  decimal_format.cc
  deck.cc
  input_file.cc
  output_paths.cc
  read_case.cc
  run_table.cc
  sequence_csv.cc
  sweep_spec.cc
  input_echo.cc
  text_report.cc
  toml_bodies.cc
  toml_case.cc
  toml_gravity.cc
  toml_environment.cc
  toml_table.cc
  toml_parse.cc
  toml_screen.cc
  toml_sequence.cc
  trajectory_csv.cc
)
add_library(drogue::io ALIAS drogue_io)
set_target_properties(drogue_io PROPERTIES EXPORT_NAME io)
# drogue::sequence: the sequence CSV (sequence_csv.h) writes its rows; the sequence reader
# needs only its types.
target_link_libraries(drogue_io PUBLIC drogue::models drogue::output drogue::sequence drogue::quaternion)
if(DROGUE_TOML_HEADER_ONLY)
  # toml++'s parser compiled into our code (with its assertions unless NDEBUG), so that the
  # sanitizers and libFuzzer see it: scripts/fuzz.sh and scripts/sanitize.sh.
  get_target_property(_toml_inc tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(drogue_io SYSTEM PRIVATE ${_toml_inc})
  target_compile_definitions(drogue_io PRIVATE TOML_HEADER_ONLY=1)
else()
  target_link_libraries(drogue_io PRIVATE tomlplusplus::tomlplusplus)
endif()
target_compile_options(drogue_io PRIVATE ${DROGUE_WARNINGS})
