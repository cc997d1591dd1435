# SPDX-License-Identifier: Apache-2.0
# The Debian package, built by CPack from an existing build tree (nothing is
# recompiled):
#
#   cpack --config build/CPackConfig.cmake -B build/package
#   apt install ./build/package/aerolpv_<version>_<arch>.deb
#
# One package, aerolpv_<version>_<arch>.deb, installed under /usr: the CLI,
# the static library with its headers and CMake package, the built-in data
# (component Unspecified) and the Python package in
# /usr/lib/python3/dist-packages (component deb-python), whose aerolpv.plot
# draws the CLI's figures (`python3 -m aerolpv.plot`). Depends comes from
# dpkg-shlibdeps on the binary and the Python module, plus the Python modules
# they import; Recommends lists what building against the library needs.
# Checked by tests/packaging/test_deb.py (docs/installing.md).

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME aerolpv)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Boeing 747 longitudinal flight dynamics and quasi-LPV models (Marcos & Balas 2001)")
set(CPACK_PACKAGE_DESCRIPTION
    "aerolpv reproduces the B747-100/200 longitudinal model and its Jacobian, State Transformation and Function
Substitution quasi-LPV models of Marcos & Balas (2001): trim, exact linearisation, simulation and export
to MATLAB/Octave (.mat), JSON and CSV. Contains the aerolpv command, the C++ library with headers and CMake
package (find_package(aerolpv)), the built-in aircraft data and the Python package (with the plotting of aerolpv.plot).")
set(CPACK_PACKAGE_CONTACT "aerolpv developers <aerolpv@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)

set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_COMPONENTS_ALL Unspecified)
if(TARGET aerolpv_python)
  list(APPEND CPACK_COMPONENTS_ALL deb-python)
endif()

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# python3-matplotlib: aerolpv.plot (the CLI's reproduce, trim-map --plot and control-study draw their figures with it).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3-matplotlib")
if(AEROLPV_DEB_PYTHON_DEPENDS)
  string(PREPEND CPACK_DEBIAN_PACKAGE_DEPENDS "${AEROLPV_DEB_PYTHON_DEPENDS}, ")
endif()
# What find_package(aerolpv) finds again (aerolpvConfig.cmake).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "g++, cmake, pkg-config, libeigen3-dev, libboost-dev, libfmt-dev, nlohmann-json3-dev, coinor-libclp-dev, libmatio-dev")

include(CPack)
