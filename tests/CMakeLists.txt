find_package(GTest REQUIRED)
include(GoogleTest)

# drogue_add_test(NAME SOURCE [LIBS...]): one GoogleTest binary per test file.
function(drogue_add_test name source)
  # While several people add tests at once a listed file may not exist yet: say so loudly.
  if(NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${source}")
    message(WARNING "drogue_add_test: ${source} does not exist; ${name} not built")
    return()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE drogue::core drogue::legacy_euler GTest::gtest_main ${ARGN})
  target_compile_definitions(${name} PRIVATE
    DROGUE_DATA_DIR="${DROGUE_DATA_DIR}" DROGUE_SHARED_DIR="${DROGUE_SHARED_DIR}")
  target_compile_options(${name} PRIVATE ${DROGUE_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# (tests, one per line)
drogue_add_test(deck_test io/deck_test.cc)
drogue_add_test(nesc_single_body_test core/nesc_single_body_test.cc)
drogue_add_test(aero_loads_test core/aero_loads_test.cc)
drogue_add_test(aero_table_test core/aero_table_test.cc)
drogue_add_test(integrators_test core/integrators_test.cc)
drogue_add_test(tethered_system_test core/tethered_system_test.cc)
drogue_add_test(atmosphere_test core/atmosphere_test.cc)
drogue_add_test(rigid_body_dynamics_test core/rigid_body_dynamics_test.cc)
drogue_add_test(equations_of_motion_test legacy_euler/equations_of_motion_test.cc)
drogue_add_test(units_test core/units_test.cc)
drogue_add_test(parachute_inflation_test core/parachute_inflation_test.cc)

if(DROGUE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
