# Installation: public headers (under their repository paths, so "core/models/units.h" is
# included the same way inside and outside the tree), the libraries, the drogue executable
# and an exported drogue:: target set with its package config, so that a consumer's
# find_package(drogue) gives drogue::models, ::output, ::numerics, ::quaternion, ::multibody,
# ::sequence, ::io, ::legacy_euler, ::compare, ::sweep and ::app.
include(CMakePackageConfigHelpers)

set(DROGUE_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/drogue" CACHE STRING
    "Where drogueConfig.cmake is installed, relative to the prefix")

# Every header of the library folders is public (tools/ is the CLI only, tests/ is not
# installed); a directory install keeps new headers from being forgotten.
install(DIRECTORY core legacy_euler
  DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
  FILES_MATCHING PATTERN "*.h")

install(TARGETS
    drogue_ceres_headers drogue_models drogue_output drogue_numerics drogue_quaternion
    drogue_multibody drogue_sequence drogue_io drogue_legacy_euler drogue_compare drogue_sweep
    drogue_app
  EXPORT drogueTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(TARGETS drogue RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

install(EXPORT drogueTargets
  NAMESPACE drogue::
  DESTINATION "${DROGUE_INSTALL_CMAKEDIR}")

# Static libraries carry their PRIVATE compiled dependencies in the link interface
# ($<LINK_ONLY:tomlplusplus::tomlplusplus> of drogue::io), so the config must find them
# again; shared libraries do not need them.
get_target_property(_drogue_io_type drogue_io TYPE)
if(_drogue_io_type STREQUAL "STATIC_LIBRARY")
  set(DROGUE_FIND_PRIVATE_DEPENDENCIES ON)
else()
  set(DROGUE_FIND_PRIVATE_DEPENDENCIES OFF)
endif()

configure_package_config_file(cmake/drogueConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/drogueConfig.cmake"
  INSTALL_DESTINATION "${DROGUE_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/drogueConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}"
  COMPATIBILITY SameMinorVersion)  # 0.x: a minor version may break the API
install(FILES
    "${CMAKE_CURRENT_BINARY_DIR}/drogueConfig.cmake"
    "${CMAKE_CURRENT_BINARY_DIR}/drogueConfigVersion.cmake"
  DESTINATION "${DROGUE_INSTALL_CMAKEDIR}")
