# drogue_output: the output row (98 1974 variables, FROZEN, quaternions) and the
# rules that fill it from the shared models' results, for both formulations.
add_library(drogue_output
  load_columns.cc
  output_schema.cc
)
add_library(drogue::output ALIAS drogue_output)
set_target_properties(drogue_output PROPERTIES EXPORT_NAME output)
target_link_libraries(drogue_output PUBLIC drogue::models)
target_compile_options(drogue_output PRIVATE ${DROGUE_WARNINGS})
