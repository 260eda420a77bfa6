# The Python module `drogue`: the compiled extension _drogue (pybind11) and the pure-Python
# package around it, assembled in build/python/drogue so that PYTHONPATH=build/python
# imports it without installing.
set(DROGUE_PYTHON_DIR "${CMAKE_CURRENT_BINARY_DIR}" PARENT_SCOPE)

# Link-time optimisation by CMake's own flags (-flto=auto with GCC, so the LTRANS jobs run in
# parallel) instead of pybind11's plain -flto, whose link warned "using serial compilation of
# 7 LTRANS jobs": pybind11 adds its flags only while CMAKE_INTERPROCEDURAL_OPTIMIZATION is
# undefined. Release only, as pybind11 did (no LTO in Debug and RelWithDebInfo).
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(_drogue MODULE
  src/module.cc
  src/case_binding.cc
  src/run_binding.cc
  src/sweep_binding.cc
)
set_target_properties(_drogue PROPERTIES INTERPROCEDURAL_OPTIMIZATION_RELEASE ON
                                         INTERPROCEDURAL_OPTIMIZATION_MINSIZEREL ON)
target_include_directories(_drogue PRIVATE "${PROJECT_SOURCE_DIR}")
target_link_libraries(_drogue PRIVATE drogue::app drogue::sweep drogue::compare
                      $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_compile_options(_drogue PRIVATE -Wall -Wextra)
set_target_properties(_drogue PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/drogue")

# The package's .py files, copied next to the extension on every build.
file(GLOB DROGUE_PY_FILES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/drogue/*.py")
set(copied "")
foreach(f IN LISTS DROGUE_PY_FILES)
  get_filename_component(name "${f}" NAME)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/drogue/${name}")
  add_custom_command(OUTPUT "${out}" COMMAND ${CMAKE_COMMAND} -E copy_if_different "${f}" "${out}"
                     DEPENDS "${f}" COMMENT "python/drogue/${name}")
  list(APPEND copied "${out}")
endforeach()

# What the extension is built for (interpreter, ABI) and the project's version, which
# drogue/__init__.py checks before importing it (a clear ImportError under another
# interpreter) and setup.py reads: the one source of the version is project() above.
configure_file(build_info.py.in "${CMAKE_CURRENT_BINARY_DIR}/drogue/_build_info.py" @ONLY)

add_custom_target(drogue_python ALL DEPENDS ${copied} _drogue)
