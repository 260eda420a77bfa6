find_package(GTest REQUIRED)
find_package(Threads REQUIRED)
include(GoogleTest)

# drogue_add_test(NAME SOURCE [LIBS...]): one GoogleTest binary per test file, linking only
# the layers it includes (LIBS: drogue::models … drogue::tools; none for a test that runs
# the program), so a test cannot lean on a layer above the one it tests.
function(drogue_add_test name source)
  # A listed test that does not exist is an error: a warning let tests vanish unnoticed.
  if(NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${source}")
    message(FATAL_ERROR "drogue_add_test: ${source} does not exist (test ${name})")
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARGN})
  target_compile_definitions(${name} PRIVATE DROGUE_DATA_DIR="${DROGUE_DATA_DIR}")
  target_compile_options(${name} PRIVATE ${DROGUE_WARNINGS})
  # Each test binary writes under its own folder of this build tree (::testing::TempDir()),
  # not the machine's shared /tmp, where another checkout's run leaves files of the same names.
  set(tmp "${CMAKE_CURRENT_BINARY_DIR}/test_tmp/${name}")
  file(MAKE_DIRECTORY "${tmp}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "TEST_TMPDIR=${tmp}/")
endfunction()

# (tests, one per line)
drogue_add_test(decelerator_roll_test core/compare/decelerator_roll_test.cc drogue::models drogue::io drogue::compare)
drogue_add_test(exact_reference_test core/compare/exact_reference_test.cc drogue::models drogue::compare drogue::tools nlohmann_json::nlohmann_json)
drogue_add_test(linearize_command_test tools/linearize_command_test.cc drogue::tools)
drogue_add_test(comparison_windows_test core/compare/comparison_windows_test.cc drogue::io drogue::compare)
drogue_add_test(freeze_study_test core/compare/freeze_study_test.cc drogue::models drogue::io drogue::compare)
drogue_add_test(cross_formulation_test acceptance/cross_formulation_test.cc drogue::models drogue::output drogue::quaternion drogue::io drogue::legacy_euler)
drogue_add_test(euler_overlay_test acceptance/euler_overlay_test.cc drogue::output drogue::quaternion drogue::io drogue::legacy_euler drogue::compare)
drogue_add_test(angular_momentum_runs_test acceptance/angular_momentum_runs_test.cc drogue::models drogue::quaternion drogue::io drogue::legacy_euler)
drogue_add_test(options_1974_runs_test acceptance/options_1974_runs_test.cc drogue::models drogue::output drogue::quaternion drogue::io drogue::legacy_euler)
drogue_add_test(divergence_test core/compare/divergence_test.cc drogue::models drogue::quaternion drogue::compare)
drogue_add_test(attribution_test core/compare/attribution_test.cc drogue::io drogue::compare)
drogue_add_test(compare_command_test tools/compare_command_test.cc drogue::models drogue::quaternion drogue::compare drogue::tools nlohmann_json::nlohmann_json)
drogue_add_test(validation_cases_test acceptance/validation_cases_test.cc drogue::models drogue::quaternion drogue::io drogue::legacy_euler)
drogue_add_test(nesc_wind_cases_test acceptance/nesc_wind_cases_test.cc drogue::models drogue::numerics drogue::quaternion drogue::io drogue::legacy_euler)
drogue_add_test(wind_invariance_test acceptance/wind_invariance_test.cc drogue::output drogue::quaternion drogue::io drogue::legacy_euler)
drogue_add_test(through_vertical_cases_test legacy_euler/through_vertical_cases_test.cc drogue::models drogue::output drogue::quaternion drogue::io drogue::legacy_euler)
drogue_add_test(freeze_window_test legacy_euler/freeze_window_test.cc drogue::output drogue::io drogue::legacy_euler)
drogue_add_test(legacy_work_limits_test legacy_euler/work_limits_test.cc drogue::models drogue::output drogue::io drogue::legacy_euler)
drogue_add_test(quaternion_simulation_test core/quaternion/quaternion_simulation_test.cc drogue::models drogue::quaternion drogue::io)
drogue_add_test(quaternion_work_limits_test core/quaternion/quaternion_work_limits_test.cc drogue::models drogue::quaternion drogue::io)
drogue_add_test(decelerator_damping_test core/quaternion/decelerator_damping_test.cc drogue::models drogue::quaternion drogue::io)
drogue_add_test(sample_run_test acceptance/sample_run_test.cc drogue::output drogue::io drogue::legacy_euler)
drogue_add_test(srb_recovery_test acceptance/srb_recovery_test.cc drogue::models drogue::output drogue::io drogue::quaternion drogue::multibody drogue::sequence)
drogue_add_test(sequence_1974_drogue_test acceptance/sequence_1974_drogue_test.cc drogue::models drogue::output drogue::io drogue::quaternion drogue::sequence)
drogue_add_test(shared_model_threads_test acceptance/shared_model_threads_test.cc drogue::models drogue::quaternion drogue::io drogue::legacy_euler Threads::Threads)
drogue_add_test(deck_test core/io/deck_test.cc drogue::models drogue::io)
drogue_add_test(case_relations_test core/io/case_relations_test.cc drogue::io)
drogue_add_test(toml_case_test core/io/toml_case_test.cc drogue::models drogue::io)
drogue_add_test(toml_bodies_test core/io/toml_bodies_test.cc drogue::models drogue::io)
drogue_add_test(toml_sequence_test core/io/toml_sequence_test.cc drogue::models drogue::io)
drogue_add_test(toml_canopy_test core/io/toml_canopy_test.cc drogue::models drogue::io drogue::sequence)
drogue_add_test(canopy_1974_test core/io/canopy_1974_test.cc drogue::models drogue::io drogue::sequence)
drogue_add_test(toml_environment_test core/io/toml_environment_test.cc drogue::models drogue::io)
drogue_add_test(trajectory_csv_test core/io/trajectory_csv_test.cc drogue::models drogue::io)
drogue_add_test(decimal_format_test core/io/decimal_format_test.cc drogue::io)
drogue_add_test(input_echo_test core/io/input_echo_test.cc drogue::io)
drogue_add_test(convert_command_test tools/convert_command_test.cc drogue::models drogue::io drogue::tools)
drogue_add_test(run_command_test tools/run_command_test.cc drogue::models drogue::quaternion drogue::io drogue::legacy_euler drogue::tools)
drogue_add_test(sequence_run_test tools/sequence_run_test.cc drogue::tools)
drogue_add_test(aero_loads_test core/models/aero_loads_test.cc drogue::models)
drogue_add_test(aero_table_test core/models/aero_table_test.cc drogue::models)
drogue_add_test(added_mass_rates_test core/models/added_mass_rates_test.cc drogue::models drogue::io)
drogue_add_test(work_limits_test core/models/work_limits_test.cc drogue::models)
drogue_add_test(equations_of_motion_test legacy_euler/equations_of_motion_test.cc drogue::legacy_euler)
drogue_add_test(lagrangian_check_test legacy_euler/lagrangian_check_test.cc drogue::legacy_euler)
drogue_add_test(atmosphere_test core/models/atmosphere_test.cc drogue::models)
drogue_add_test(gravity_test core/models/gravity_test.cc drogue::models)
drogue_add_test(environment_test core/models/environment_test.cc drogue::models)
drogue_add_test(integrators_test core/numerics/integrators_test.cc drogue::models drogue::numerics drogue::multibody)
drogue_add_test(nesc_single_body_test core/multibody/nesc_single_body_test.cc drogue::numerics drogue::multibody)
drogue_add_test(rigid_body_dynamics_test core/multibody/rigid_body_dynamics_test.cc drogue::numerics drogue::multibody)
drogue_add_test(tethered_pair_test core/multibody/tethered_pair_test.cc drogue::numerics drogue::multibody)
drogue_add_test(multibody_conservation_test core/multibody/conservation_test.cc drogue::numerics drogue::multibody)
drogue_add_test(multibody_link_states_test core/multibody/link_states_test.cc drogue::numerics drogue::multibody)
drogue_add_test(multibody_energy_test core/multibody/energy_test.cc drogue::numerics drogue::multibody)
drogue_add_test(multibody_wave_speed_test core/multibody/wave_speed_test.cc drogue::numerics drogue::multibody)
drogue_add_test(multibody_massless_limit_test core/multibody/massless_limit_test.cc drogue::numerics drogue::multibody)
drogue_add_test(multibody_model_test core/multibody/model_test.cc drogue::models drogue::multibody)
drogue_add_test(sequence_apply_actions_test core/sequence/apply_actions_test.cc drogue::models drogue::sequence)
drogue_add_test(sequence_event_location_test core/sequence/event_location_test.cc drogue::models drogue::sequence)
drogue_add_test(sequence_runner_test core/sequence/sequence_runner_test.cc drogue::models drogue::sequence)
drogue_add_test(sequence_simultaneous_events_test core/sequence/simultaneous_events_test.cc drogue::models drogue::sequence)
drogue_add_test(sequence_table_overrun_test core/sequence/table_overrun_test.cc drogue::models drogue::sequence)
drogue_add_test(sequence_load_peaks_test core/sequence/load_peaks_test.cc drogue::models drogue::sequence)
drogue_add_test(sequence_deployment_test core/sequence/deployment_test.cc drogue::models drogue::multibody drogue::sequence)
drogue_add_test(riser_reduction_test core/sequence/riser_reduction_test.cc drogue::models drogue::multibody drogue::sequence)
drogue_add_test(pflanz_inflation_test core/sequence/pflanz_inflation_test.cc drogue::models drogue::sequence)
drogue_add_test(canopy_stages_test core/sequence/canopy_stages_test.cc drogue::models drogue::sequence)
drogue_add_test(canopy_apparent_mass_test core/sequence/canopy_apparent_mass_test.cc drogue::models drogue::sequence)
drogue_add_test(sequence_validation_test core/sequence/sequence_validation_test.cc drogue::models drogue::sequence)
drogue_add_test(sequence_hardening_test core/sequence/sequence_hardening_test.cc drogue::models drogue::multibody drogue::sequence)
drogue_add_test(direct_bodies_test core/quaternion/direct_bodies_test.cc drogue::models drogue::numerics drogue::quaternion drogue::io drogue::legacy_euler drogue::tools nlohmann_json::nlohmann_json)
drogue_add_test(apparent_mass_rates_test core/multibody/apparent_mass_rates_test.cc drogue::numerics drogue::multibody)
drogue_add_test(mass_flux_closed_form_test core/quaternion/mass_flux_closed_form_test.cc drogue::models drogue::quaternion drogue::io)
drogue_add_test(added_mass_coupling_test core/multibody/added_mass_coupling_test.cc drogue::numerics drogue::multibody)
drogue_add_test(units_test core/models/units_test.cc drogue::models)
drogue_add_test(euler_kinematics_1974_test core/models/euler_kinematics_1974_test.cc drogue::models)
drogue_add_test(parachute_inflation_test core/models/parachute_inflation_test.cc drogue::models)
drogue_add_test(added_mass_test core/models/added_mass_test.cc drogue::models)
drogue_add_test(automatic_step_test core/models/automatic_step_test.cc drogue::models)
drogue_add_test(tether_spring_test core/models/tether_spring_test.cc drogue::models)
drogue_add_test(quaternion_jacobian_test core/quaternion/quaternion_jacobian_test.cc drogue::models drogue::quaternion drogue::io)
drogue_add_test(plotting_test tools/plotting_test.cc drogue::tools)
drogue_add_test(cli_hardening_test tools/cli_hardening_test.cc drogue::tools)
# It runs the program: the binary's path, and the program built first.
target_compile_definitions(cli_hardening_test PRIVATE DROGUE_EXE="$<TARGET_FILE:drogue>")
add_dependencies(cli_hardening_test drogue)
drogue_add_test(file_hardening_test tools/file_hardening_test.cc drogue::tools nlohmann_json::nlohmann_json)
target_compile_definitions(file_hardening_test PRIVATE DROGUE_EXE="$<TARGET_FILE:drogue>")
add_dependencies(file_hardening_test drogue)
drogue_add_test(sweep_hardening_test tools/sweep_hardening_test.cc nlohmann_json::nlohmann_json)
target_include_directories(sweep_hardening_test PRIVATE "${PROJECT_SOURCE_DIR}")  # tests/tools/cli_runner.h
target_compile_definitions(sweep_hardening_test PRIVATE DROGUE_EXE="$<TARGET_FILE:drogue>")
add_dependencies(sweep_hardening_test drogue)

# The layout's rules (docs/architecture.md, "Dependencies"), read from the tree: includes
# follow the targets' links, namespaces follow the folders, python/ includes nothing from tools/.
if(Python3_Interpreter_FOUND)
  add_test(NAME layout_check
           COMMAND ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/scripts/check_layers.py"
                   "${PROJECT_SOURCE_DIR}")
endif()

# The Python module's pytest suite (python/tests), against build/python. pytest's exit
# status 5 ("no tests collected") is non-zero, so CTest counts it as a failure.
if(DROGUE_BUILD_PYTHON)
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   "${PROJECT_SOURCE_DIR}/python/tests")
  set_tests_properties(python_pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;DROGUE_CLI=$<TARGET_FILE:drogue>"
    LABELS python TIMEOUT 300)
  # pip install . into a fresh venv, the installed package from another folder
  # (tests/python/pip_install_test.sh); the extension and the program come from this build
  # directory, so the test compiles nothing when it is up to date. Skipped (77) only where
  # the interpreter has no venv module.
  add_test(NAME python_pip_install
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/python/pip_install_test.sh"
                   ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}" "${PROJECT_BINARY_DIR}"
                   "${PROJECT_VERSION}")
  set_tests_properties(python_pip_install PROPERTIES SKIP_RETURN_CODE 77 LABELS python
                       TIMEOUT 600)
endif()

# Install + find_package(drogue) from a consumer project (ctest -L package).
add_subdirectory(package)

if(DROGUE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
drogue_add_test(sweep_spec_test core/io/sweep_spec_test.cc drogue::models drogue::io)
drogue_add_test(case_overlay_test core/sweep/case_overlay_test.cc drogue::models drogue::io drogue::sweep)
drogue_add_test(sampling_test core/sweep/sampling_test.cc drogue::sweep)
drogue_add_test(sweep_runner_test core/sweep/sweep_runner_test.cc drogue::models drogue::io drogue::sweep)
drogue_add_test(statistics_test core/sweep/statistics_test.cc drogue::sweep)
drogue_add_test(tolerance_bounds_test core/sweep/tolerance_bounds_test.cc drogue::sweep)
drogue_add_test(bootstrap_test core/sweep/bootstrap_test.cc drogue::sweep)
drogue_add_test(sweep_report_test core/sweep/sweep_report_test.cc drogue::io drogue::sweep)
drogue_add_test(censoring_test core/sweep/censoring_test.cc drogue::models drogue::io drogue::compare drogue::sweep)
drogue_add_test(sweep_until_test core/sweep/sweep_until_test.cc drogue::models drogue::io drogue::sweep)
drogue_add_test(envelopes_test core/sweep/envelopes_test.cc drogue::io drogue::sweep)
drogue_add_test(rank_correlation_test core/sweep/rank_correlation_test.cc drogue::sweep)
drogue_add_test(kept_trajectories_test core/sweep/kept_trajectories_test.cc drogue::models drogue::io drogue::sweep)
drogue_add_test(sensitivity_test core/sweep/sensitivity_test.cc drogue::models drogue::quaternion drogue::io drogue::sweep)
drogue_add_test(sequence_overlay_test core/sweep/sequence_overlay_test.cc drogue::models drogue::io drogue::sweep)
drogue_add_test(canopy_overlay_test core/sweep/canopy_overlay_test.cc drogue::models drogue::io drogue::sweep)
drogue_add_test(canopy_1974_sweep_test core/sweep/canopy_1974_sweep_test.cc drogue::models drogue::io drogue::sweep)
drogue_add_test(sequence_sweep_test core/sweep/sequence_sweep_test.cc drogue::io drogue::sweep)
drogue_add_test(sample_pool_test core/sweep/sample_pool_test.cc drogue::models drogue::sweep)
drogue_add_test(sweep_checkpoint_test core/sweep/sweep_checkpoint_test.cc drogue::models drogue::sweep)
drogue_add_test(sweep_command_test tools/sweep_command_test.cc drogue::tools nlohmann_json::nlohmann_json)
add_subdirectory(fuzz)
drogue_add_test(run_table_test core/io/run_table_test.cc drogue::models drogue::io)
drogue_add_test(view_command_test tools/view_command_test.cc drogue::models drogue::io drogue::tools nlohmann_json::nlohmann_json)

# The viewer in headless Chromium (tools/viewer/test/view_page_test.mjs): skipped (77), never
# failed, where node, Chromium or the viewer's node modules are absent.
find_program(DROGUE_NODE node)
if(DROGUE_NODE)
  add_test(NAME viewer_browser_test
           COMMAND ${DROGUE_NODE} ${PROJECT_SOURCE_DIR}/tools/viewer/test/view_page_test.mjs
                   $<TARGET_FILE:drogue> ${DROGUE_DATA_DIR}/sample/sample_54ft_drogue.deck
                   ${CMAKE_CURRENT_BINARY_DIR}/viewer_browser_test)
else()
  add_test(NAME viewer_browser_test
           COMMAND sh -c "echo 'SKIP: node not found (scripts/install-deps.sh installs it)'; exit 77")
endif()
set_tests_properties(viewer_browser_test PROPERTIES LABELS browser SKIP_RETURN_CODE 77
                     TIMEOUT 120)
