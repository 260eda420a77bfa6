# The package test (cmake -P): installs drogue's build tree into a fresh prefix in WORK_DIR
# (outside the source tree), configures and builds tests/package/consumer there against it
# with find_package(drogue), and runs it on the sample deck.
#
# -D arguments: DROGUE_BUILD_DIR, CONSUMER_SOURCE_DIR, WORK_DIR, CXX_COMPILER,
# CXX_COMPILER_LAUNCHER (may be empty), BUILD_TYPE, SAMPLE_DECK, PRINTED_CSV.
foreach(v DROGUE_BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR CXX_COMPILER BUILD_TYPE SAMPLE_DECK
          PRINTED_CSV)
  if(NOT DEFINED ${v} OR "${${v}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer_test.cmake: -D${v}= missing")
  endif()
endforeach()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}")
  endif()
endfunction()

set(prefix "${WORK_DIR}/prefix")
set(source "${WORK_DIR}/consumer")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
file(COPY "${CONSUMER_SOURCE_DIR}/" DESTINATION "${source}")

run("${CMAKE_COMMAND}" --install "${DROGUE_BUILD_DIR}" --prefix "${prefix}")

set(launcher "")
if(NOT "${CXX_COMPILER_LAUNCHER}" STREQUAL "")
  set(launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${CXX_COMPILER_LAUNCHER}")
endif()
# No package registry: drogue must come from the prefix, not from anything the build left.
run("${CMAKE_COMMAND}" -S "${source}" -B "${build}" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
    "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}" ${launcher} "-DCMAKE_PREFIX_PATH=${prefix}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
file(STRINGS "${build}/CMakeCache.txt" drogue_dir REGEX "^drogue_DIR:")
string(REGEX REPLACE "^drogue_DIR:[A-Z]+=" "" drogue_dir "${drogue_dir}")
file(REAL_PATH "${prefix}" real_prefix)
file(REAL_PATH "${drogue_dir}" real_drogue_dir)
string(FIND "${real_drogue_dir}" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "drogue was found at ${drogue_dir}, not in the prefix ${prefix}")
endif()

run("${CMAKE_COMMAND}" --build "${build}" -j 2)
run("${build}/drogue_consumer" "${SAMPLE_DECK}" "${PRINTED_CSV}")
# The installed command line runs the same case (its summary names the peak TENS).
run("${prefix}/bin/drogue" run "${SAMPLE_DECK}")
