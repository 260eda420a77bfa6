# drogue_app: what a front end (the drogue command line, the Python module) does around the
# engine, kept once so both behave alike: one request per command (run, compare, sweep) —
# its options' parsing and checks, and the stages the command runs — reading the case
# argument, running a sequence case file with its CSV and summary.
add_library(drogue_app
  case_loading.cc
  compare_request.cc
  linearize_request.cc
  option_checks.cc
  run_request.cc
  sequence_case_run.cc
  sweep_request.cc
)
add_library(drogue::app ALIAS drogue_app)
set_target_properties(drogue_app PROPERTIES EXPORT_NAME app)
target_link_libraries(drogue_app PUBLIC drogue::quaternion drogue::legacy_euler drogue::io
                                        drogue::sequence drogue::compare drogue::sweep)
target_compile_options(drogue_app PRIVATE ${DROGUE_WARNINGS})
