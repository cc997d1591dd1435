# SPDX-License-Identifier: Apache-2.0
# Install rules of aerolpv and its CMake package, so that a downstream project
# can do
#
#   find_package(aerolpv 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE aerolpv::aerolpv)
#
# (docs/installing.md). Layout under the prefix:
#   bin/aerolpv                              the CLI
#   lib/<triplet>/libaerolpv.a               the library (static, see below; <triplet> is
#                                            Debian's multiarch directory, e.g. x86_64-linux-gnu)
#   include/aerolpv/...                      headers, with the generated version.h
#   lib/<triplet>/cmake/aerolpv/             aerolpvConfig.cmake, ...Version.cmake, ...Targets.cmake
#   share/aerolpv/data/                      the built-in aircraft data (not data/jsbsim, below)
#   share/doc/aerolpv/LICENSE, NOTICE        the licence (component licence; the .deb has
#                                            its copyright file instead, AerolpvPackaging.cmake)
#   share/man/man1/aerolpv*.1.gz             man pages      } generated from the CLI's --help
#   share/bash-completion/completions/aerolpv               } (AerolpvCliDocs.cmake)
#
# Permissions are Debian's: directories 0755, files 0644, programs 0755.
#
# data/jsbsim/ (third-party JSBSim aircraft files under their own LGPL/GPL
# headers, read by the aircraft importer) is never installed: the installed
# tree and the .deb stay Apache-2.0 plus the NASA-derived data, and an
# installed aerolpv is pointed at the user's own JSBSim or FlightGear
# checkout (docs/licences.md).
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

set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

set(AEROLPV_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/aerolpv)
set(AEROLPV_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/aerolpv/data)

install(TARGETS aerolpv EXPORT aerolpvTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS aerolpv_cli)
install(DIRECTORY include/ ${PROJECT_BINARY_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${AEROLPV_DATA_INSTALL_DIR}
  PATTERN jsbsim EXCLUDE)
install(FILES LICENSE NOTICE DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT licence)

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
