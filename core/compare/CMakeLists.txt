# drogue_compare: the whole comparison of the two formulations — running both, divergence,
# freeze windows, exact references, reports, the freeze study.
add_library(drogue_compare
  compare_report.cc
  attribution.cc
  comparison.cc
  divergence.cc
  exact_reference.cc
  freeze_study.cc
)
add_library(drogue::compare ALIAS drogue_compare)
set_target_properties(drogue_compare PROPERTIES EXPORT_NAME compare)
target_link_libraries(drogue_compare PUBLIC drogue::quaternion drogue::legacy_euler drogue::io)
# JSON reports. Header-only, so a build-interface dependency: the installed static library's
# link interface does not name it and consumers need not have it.
target_link_libraries(drogue_compare PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_compile_options(drogue_compare PRIVATE ${DROGUE_WARNINGS})
