# SPDX-License-Identifier: Apache-2.0
# Install rules of aerolpv and its CMake package, so that a downstream project
# can do
#
#   find_package(aerolpv 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE aerolpv::aerolpv)
#
# (docs/installing.md). Layout under the prefix:
#   bin/aerolpv                              the CLI
#   lib/libaerolpv.a                         the library (static, see below)
#   include/aerolpv/...                      headers, with the generated version.h
#   lib/cmake/aerolpv/                       aerolpvConfig.cmake, ...Version.cmake, ...Targets.cmake
#   share/aerolpv/data/                      the built-in aircraft data
#
# The figures the CLI draws (trim-map --plot, reproduce, control-study) come
# from the Python package, `python3 -m aerolpv.plot` (python/CMakeLists.txt:
# component python, or the .deb's deb-python); nothing else is installed for them.
#
# The library stays static: the CLI and the Python module embed it, so neither
# needs an rpath, an ldconfig run or a shared-library ABI (SONAME) policy, and
# the .deb ships no shared library. The price is that a consumer links the
# library's private dependencies too (OpenMP, CLP, matio): the exported target
# names them as $<LINK_ONLY:...>, and aerolpvConfig.cmake finds them again.

include(CMakePackageConfigHelpers)

set(AEROLPV_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/aerolpv)
set(AEROLPV_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/aerolpv/data)

install(TARGETS aerolpv EXPORT aerolpvTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS aerolpv_cli)
install(DIRECTORY include/ ${PROJECT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${AEROLPV_DATA_INSTALL_DIR})

install(EXPORT aerolpvTargets NAMESPACE aerolpv:: DESTINATION ${AEROLPV_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/aerolpvConfig.cmake.in
  ${PROJECT_BINARY_DIR}/cmake/aerolpvConfig.cmake
  INSTALL_DESTINATION ${AEROLPV_CMAKE_INSTALL_DIR}
  PATH_VARS AEROLPV_DATA_INSTALL_DIR)
# 0.x: only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/aerolpvConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/aerolpvConfig.cmake ${PROJECT_BINARY_DIR}/cmake/aerolpvConfigVersion.cmake
  DESTINATION ${AEROLPV_CMAKE_INSTALL_DIR})
