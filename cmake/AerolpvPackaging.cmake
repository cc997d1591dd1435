# SPDX-License-Identifier: Apache-2.0
# The Debian package, built by CPack from an existing build tree (nothing is
# recompiled):
#
#   cpack --config build/CPackConfig.cmake -B build/package
#   apt install ./build/package/aerolpv_<version>-<release>_<arch>.deb
#
# One package, aerolpv_<version>-1_<arch>.deb, installed under /usr:
#   component Unspecified  the CLI, the static library (multiarch directory),
#                          headers, CMake package, built-in data, man pages,
#                          bash completion (AerolpvInstall.cmake, AerolpvCliDocs.cmake)
#   component deb-python   the Python package in /usr/lib/python3/dist-packages
#                          (python/CMakeLists.txt)
#   component deb-doc      /usr/share/doc/aerolpv: copyright (machine-readable,
#                          packaging/debian/copyright), changelog.Debian.gz
#                          (packaging/debian/changelog) and changelog.gz (CHANGELOG.md);
#                          /usr/share/lintian/overrides/aerolpv
#                          (packaging/debian/lintian-overrides)
# The plain `cmake --install` installs LICENSE and NOTICE (component licence)
# instead of the Debian files; the .deb carries both in its copyright file.
#
# lintian accepts the package with no error and no warning
# (tests/packaging/test_lintian.py); the tags that remain are listed, with
# the reason for each, in docs/installing.md. Depends comes from
# dpkg-shlibdeps on the binary and the Python module, plus the Python modules
# they import; Recommends lists what building against the library needs.
# Checked by tests/packaging/test_deb.py (docs/installing.md).

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME aerolpv)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
# The Debian revision: the upstream version is the project's; this counts
# packagings of it (the top entry of packaging/debian/changelog must match).
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
# The synopsis (at most 80 characters, no package name, no full stop) and
# the long description (lines of at most 80 characters), as lintian wants.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Boeing 747 longitudinal flight dynamics and quasi-LPV models")
# CPack puts the summary first and indents the rest (an empty line becomes " .").
set(CPACK_PACKAGE_DESCRIPTION
    "aerolpv models the nonlinear longitudinal motion of the Boeing 747-100/200
on the Hanke (NASA CR-114494) aerodynamic tables and builds its Jacobian,
State Transformation and Function Substitution quasi-LPV models, after
Marcos and Balas (2001). It trims, linearises exactly by automatic
differentiation, simulates, analyses and synthesises gridded LPV
controllers, and exports to MATLAB/Octave (.mat), JSON and CSV.

This package contains the aerolpv command with its man pages and bash
completion, the static C++ library with its headers and CMake package
(find_package(aerolpv)), the built-in aircraft data and the Python package
aerolpv (with the plotting of aerolpv.plot).")
set(CPACK_PACKAGE_CONTACT "aerolpv developers <aerolpv@lists.aerolpv.org>")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${CPACK_PACKAGE_CONTACT}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_COMPONENTS_ALL Unspecified deb-doc)
if(TARGET aerolpv_python)
  list(APPEND CPACK_COMPONENTS_ALL deb-python)
endif()

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
# Files 0644, programs and directories 0755, root:root, in data.tar and in
# control.tar (md5sums, control) alike.
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# python3-matplotlib: aerolpv.plot (the CLI's reproduce, trim-map --plot and control-study draw their figures with it).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-matplotlib")
if(AEROLPV_DEB_PYTHON_DEPENDS)
  string(PREPEND CPACK_DEBIAN_PACKAGE_DEPENDS "${AEROLPV_DEB_PYTHON_DEPENDS}, ")
endif()
# What find_package(aerolpv) finds again (aerolpvConfig.cmake), and libdsdp-dev,
# whose /usr/lib/libdsdp.so the exported target names for linking.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "g++, cmake, pkg-config, libeigen3-dev, libboost-dev, libfmt-dev, nlohmann-json3-dev, coinor-libclp-dev, libmatio-dev, libdsdp-dev, libpugixml-dev, zlib1g-dev")

# /usr/share/doc/aerolpv (Debian policy 12.5, 12.7): copyright as is, the
# two changelogs compressed with gzip -9n (no name, no time stamp), at build time.
set(AEROLPV_DEB_DOC_DIR ${PROJECT_BINARY_DIR}/deb-doc)
add_custom_command(
  OUTPUT ${AEROLPV_DEB_DOC_DIR}/changelog.Debian.gz ${AEROLPV_DEB_DOC_DIR}/changelog.gz
  COMMAND ${AEROLPV_PYTHON3} ${PROJECT_SOURCE_DIR}/tools/cli_docs.py gzip
          ${PROJECT_SOURCE_DIR}/packaging/debian/changelog ${AEROLPV_DEB_DOC_DIR}/changelog.Debian.gz
          ${PROJECT_SOURCE_DIR}/CHANGELOG.md ${AEROLPV_DEB_DOC_DIR}/changelog.gz
  DEPENDS ${PROJECT_SOURCE_DIR}/tools/cli_docs.py ${PROJECT_SOURCE_DIR}/packaging/debian/changelog
          ${PROJECT_SOURCE_DIR}/CHANGELOG.md
  COMMENT "aerolpv: changelogs for the Debian package"
  VERBATIM)
add_custom_target(aerolpv_deb_doc ALL
  DEPENDS ${AEROLPV_DEB_DOC_DIR}/changelog.Debian.gz ${AEROLPV_DEB_DOC_DIR}/changelog.gz)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/debian/copyright
              ${AEROLPV_DEB_DOC_DIR}/changelog.Debian.gz ${AEROLPV_DEB_DOC_DIR}/changelog.gz
  DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT deb-doc EXCLUDE_FROM_ALL)
# The one lintian warning that does not apply (no ITP bug to close: the
# package is not uploaded to Debian), overridden where lintian looks for it.
install(FILES ${PROJECT_SOURCE_DIR}/packaging/debian/lintian-overrides
  DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides RENAME aerolpv COMPONENT deb-doc EXCLUDE_FROM_ALL)

include(CPack)
