# drogue_sweep: dispersion analysis — sampling, the parallel runner over both formulations'
# entry points, per-sample metrics, statistics and the sweep's outputs.
find_package(Threads REQUIRED)
add_library(drogue_sweep
  bootstrap.cc
  case_overlay.cc
  circular_reference.cc
  convergence.cc
  divergence_metrics.cc
  envelopes.cc
  inverse_normal.cc
  kept_trajectories.cc
  rank_correlation.cc
  run_metrics.cc
  sample_pool.cc
  sampling.cc
  sample_sensitivities.cc
  sensitivity.cc
  sequence_envelopes.cc
  sequence_kept_trajectories.cc
  sequence_metrics.cc
  sequence_overlay.cc
  sequence_sensitivity.cc
  sequence_sweep.cc
  statistics.cc
  sweep_checkpoint.cc
  sweep_memory.cc
  sweep_outputs.cc
  sweep_setup.cc
  sweep_until.cc
  sweep_report.cc
  sweep_runner.cc
  tolerance_bounds.cc
)
add_library(drogue::sweep ALIAS drogue_sweep)
set_target_properties(drogue_sweep PROPERTIES EXPORT_NAME sweep)
target_link_libraries(drogue_sweep PUBLIC drogue::quaternion drogue::legacy_euler drogue::io
                                          drogue::sequence
                                          drogue::compare
                                          Threads::Threads)
target_link_libraries(drogue_sweep PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)  # summary.json
target_compile_options(drogue_sweep PRIVATE ${DROGUE_WARNINGS})
