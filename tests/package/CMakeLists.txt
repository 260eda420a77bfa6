# The package test: install, find_package(drogue) from a consumer outside the tree, run the
# sample case through the library. Alone: ctest -L package.
# Its work directory is outside the source tree, one per build tree.
if(DEFINED ENV{TMPDIR} AND IS_DIRECTORY "$ENV{TMPDIR}")
  set(_tmp "$ENV{TMPDIR}")
else()
  set(_tmp "/tmp")
endif()
string(SHA1 _build_hash "${CMAKE_BINARY_DIR}")
string(SUBSTRING "${_build_hash}" 0 12 _build_hash)
set(DROGUE_PACKAGE_TEST_DIR "${_tmp}/drogue_package_test_${_build_hash}")

add_test(NAME package_consumer
  COMMAND "${CMAKE_COMMAND}"
    "-DDROGUE_BUILD_DIR=${CMAKE_BINARY_DIR}"
    "-DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
    "-DWORK_DIR=${DROGUE_PACKAGE_TEST_DIR}"
    "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DCXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
    "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DSAMPLE_DECK=${DROGUE_DATA_DIR}/sample/sample_54ft_drogue.deck"
    "-DPRINTED_CSV=${DROGUE_DATA_DIR}/sample/printed_output_t0.42-0.47.csv"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/run_consumer_test.cmake")
set_tests_properties(package_consumer PROPERTIES LABELS package TIMEOUT 600)
