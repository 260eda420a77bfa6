cmake_minimum_required(VERSION 3.20)
project(drogue VERSION 0.1.0 LANGUAGES CXX)

# drogue: a tumbling forebody and a drogue parachute on an elastic tether, in the 1974
# Euler-angle formulation (legacy_euler/) and a quaternion Newton-Euler one (core/).

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DROGUE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DROGUE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(DROGUE_FUZZ "Also build the libFuzzer harnesses (clang; see scripts/fuzz.sh)" OFF)
option(DROGUE_TOML_HEADER_ONLY "Compile toml++ into drogue_io (sanitizer and fuzz builds)" OFF)
if(DROGUE_FUZZ)
  # Coverage for libFuzzer in every library the harnesses reach.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
set(DROGUE_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (scripts/sanitize.sh)")
if(DROGUE_SANITIZE)
  add_compile_options(-fsanitize=${DROGUE_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${DROGUE_SANITIZE})
endif()

# The Python module (python/): on by default when pybind11 and a Python 3 interpreter with
# its headers are found; the drogue libraries are then compiled position-independent so the
# extension can link them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  # Debian's interpreter, where python3-numpy, -pandas, -distributed and -pytest install
  # (a pyenv or venv python3 earlier on PATH would have none of them).
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
find_package(pybind11 CONFIG QUIET)
if(Python3_FOUND AND pybind11_FOUND)
  set(DROGUE_PYTHON_DEFAULT ON)
else()
  set(DROGUE_PYTHON_DEFAULT OFF)
endif()
option(DROGUE_BUILD_PYTHON "Build the Python module drogue (pybind11)" ${DROGUE_PYTHON_DEFAULT})
if(DROGUE_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)          # only ceres::Jet (header) is used
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED) # JSON reports of `drogue compare`
# Header-only Boost.Math: Brent's method for the peak loads between step ends
# (core/sequence/load_peaks.cc); included privately, so the installed package needs none.
find_package(Boost 1.71 REQUIRED CONFIG)

# Strict warnings on our own code only (PRIVATE on each target).
set(DROGUE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wnull-dereference)

# The data directory reaches tests through a compile definition, never the working
# directory. Tests read nothing outside the repository (reference data:
# data/validation/reference/).
set(DROGUE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")

include(GNUInstallDirs)

# Ceres is used only for its header-only ceres::Jet: its include directories, without
# linking glog and the solver. Read from Ceres::ceres when used (a generator expression),
# so the exported drogue::ceres_headers works in a consumer after find_dependency(Ceres).
add_library(drogue_ceres_headers INTERFACE)
add_library(drogue::ceres_headers ALIAS drogue_ceres_headers)
set_target_properties(drogue_ceres_headers PROPERTIES EXPORT_NAME ceres_headers)
target_include_directories(drogue_ceres_headers SYSTEM INTERFACE
  $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)

add_subdirectory(core)          # models, output, numerics, multibody, sequence, quaternion, io
add_subdirectory(legacy_euler)  # the 1974 formulation, on core/models
add_subdirectory(core/compare)  # both formulations side by side
add_subdirectory(core/sweep)    # dispersion analysis over both formulations
add_subdirectory(core/app)      # what the command line and the Python module share
add_subdirectory(tools)         # the drogue command line
if(DROGUE_BUILD_PYTHON)
  add_subdirectory(python)      # import drogue (build/python on PYTHONPATH)
endif()

include(cmake/DrogueInstall.cmake)  # headers, libraries, drogue:: targets, package config

if(DROGUE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
