# drogue_app: what a front end (the drogue command line, the Python module) does around the
# engine, kept once so both behave alike: reading the case argument, checking the run
# options, running a sequence case file with its CSV and summary.
add_library(drogue_app
  case_loading.cc
  option_checks.cc
  run_request.cc
  sequence_case_run.cc
)
add_library(drogue::app ALIAS drogue_app)
set_target_properties(drogue_app PROPERTIES EXPORT_NAME app)
target_link_libraries(drogue_app PUBLIC drogue::quaternion drogue::legacy_euler drogue::io
                                        drogue::sequence)
target_compile_options(drogue_app PRIVATE ${DROGUE_WARNINGS})
