# A project that uses an installed drogue, as a user's would: find_package(drogue) with the
# install prefix on CMAKE_PREFIX_PATH, nothing from drogue's source or build tree.
cmake_minimum_required(VERSION 3.20)
project(drogue_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(drogue 0.1 REQUIRED)
message(STATUS "drogue ${drogue_VERSION} from ${drogue_DIR}")

add_executable(drogue_consumer main.cc)
target_link_libraries(drogue_consumer PRIVATE drogue::io drogue::legacy_euler drogue::quaternion
                      drogue::multibody)

# Every installed header compiles on its own include path: one translation unit including
# them all (catches a public header that includes one that is not installed).
get_target_property(_drogue_include drogue::models INTERFACE_INCLUDE_DIRECTORIES)
list(GET _drogue_include 0 _drogue_include)
file(GLOB_RECURSE _drogue_headers RELATIVE "${_drogue_include}"
     "${_drogue_include}/core/*.h" "${_drogue_include}/legacy_euler/*.h")
list(LENGTH _drogue_headers _drogue_header_count)
if(_drogue_header_count EQUAL 0)
  message(FATAL_ERROR "no drogue headers under ${_drogue_include}")
endif()
set(_all_headers "// Generated: every installed drogue header.\n")
foreach(h IN LISTS _drogue_headers)
  string(APPEND _all_headers "#include \"${h}\"\n")
endforeach()
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/all_headers.cc" "${_all_headers}")
message(STATUS "${_drogue_header_count} installed headers under ${_drogue_include}")
add_library(drogue_all_headers OBJECT "${CMAKE_CURRENT_BINARY_DIR}/all_headers.cc")
target_link_libraries(drogue_all_headers PRIVATE drogue::compare)
