find_package(GTest REQUIRED)
include(GoogleTest)

# drogue_add_test(NAME SOURCE [LIBS...]): one GoogleTest binary per test file.
function(drogue_add_test name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE drogue::core drogue::legacy_euler GTest::gtest_main ${ARGN})
  target_compile_definitions(${name} PRIVATE
    DROGUE_DATA_DIR="${DROGUE_DATA_DIR}" DROGUE_SHARED_DIR="${DROGUE_SHARED_DIR}")
  target_compile_options(${name} PRIVATE ${DROGUE_WARNINGS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# (tests, one per line)
drogue_add_test(units_test core/units_test.cc)

if(DROGUE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
