# drogue_io: 1974 card decks, TOML cases, CSV and text outputs. The TOML library is PRIVATE:
# no public header needs it.
add_library(drogue_io
  case_fields.cc
  deck.cc
  read_case.cc
  sweep_spec.cc
  text_report.cc
  toml_case.cc
  trajectory_csv.cc
)
add_library(drogue::io ALIAS drogue_io)
set_target_properties(drogue_io PROPERTIES EXPORT_NAME io)
target_link_libraries(drogue_io PUBLIC drogue::models drogue::output)
target_link_libraries(drogue_io PRIVATE tomlplusplus::tomlplusplus)
target_compile_options(drogue_io PRIVATE ${DROGUE_WARNINGS})
