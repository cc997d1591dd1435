# SPDX-License-Identifier: Apache-2.0
# The Python package `aerolpv`: the pybind11 module `aerolpv._core` plus the
# pure-Python files in python/aerolpv/, built against Debian's /usr/bin/python3
# (which has numpy, scipy, matplotlib and pytest from the archive).
#
# Build tree: ${CMAKE_BINARY_DIR}/python/aerolpv/ holds _core*.so and copies
# of the .py files, so `PYTHONPATH=build/python python3 -c "import aerolpv"`
# works without installing (the tests use this).
# Install: component `python` into AEROLPV_PYTHON_INSTALL_DIR (default: the
# interpreter's platlib, /usr/local/lib/python3.11/dist-packages on Debian):
#   cmake --install build --component python
# (scripts/build.sh does this when the directory is writable).

set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "Python interpreter the aerolpv module is built for (Debian's, with numpy/scipy)")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
find_package(pybind11 2.10 CONFIG REQUIRED)

file(GLOB AEROLPV_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(aerolpv_python MODULE NO_EXTRAS ${AEROLPV_PY_SOURCES})
set_target_properties(aerolpv_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/aerolpv
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(aerolpv_python PRIVATE aerolpv::aerolpv aerolpv_studies)
target_compile_options(aerolpv_python PRIVATE ${AEROLPV_WARNINGS})
# pybind11 (with its Eigen, NumPy and STL casters) is the heaviest header here.
aerolpv_precompile(aerolpv_python <complex> <filesystem> <fstream> <functional> <map>
  <pybind11/pybind11.h> <pybind11/eigen.h> <pybind11/numpy.h> <pybind11/stl.h>
  <pybind11/functional.h> <pybind11/complex.h>)

# The pure-Python files (the package and its subpackages, e.g. aerolpv/plot/),
# copied next to the module whenever they change, their relative paths kept.
file(GLOB_RECURSE AEROLPV_PY_FILES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/aerolpv/*.py)
set(AEROLPV_PY_COPIES)
foreach(rel ${AEROLPV_PY_FILES})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${rel})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${rel} ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${rel}
    COMMENT "aerolpv python: ${rel}")
  list(APPEND AEROLPV_PY_COPIES ${out})
endforeach()
# The single module aerolpv/plot.py became the package aerolpv/plot/ (issue 11):
# drop an old build tree's copy.
file(REMOVE ${CMAKE_CURRENT_BINARY_DIR}/aerolpv/plot.py)
add_custom_target(aerolpv_python_files ALL DEPENDS ${AEROLPV_PY_COPIES})
add_dependencies(aerolpv_python aerolpv_python_files)

# Where `cmake --install --component python` puts the package.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
  OUTPUT_VARIABLE AEROLPV_DEFAULT_PYTHON_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
set(AEROLPV_PYTHON_INSTALL_DIR "${AEROLPV_DEFAULT_PYTHON_DIR}" CACHE PATH
    "Directory the aerolpv Python package is installed into (component python)")
function(aerolpv_install_python_package destination component)
  # 0644 like every shared object (Debian policy 10.9); CMake's default for a
  # MODULE library is 0755.
  install(TARGETS aerolpv_python
    LIBRARY DESTINATION ${destination}/aerolpv COMPONENT ${component} EXCLUDE_FROM_ALL
    PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
  foreach(rel ${AEROLPV_PY_FILES})  # aerolpv/x.py, aerolpv/plot/y.py, ...
    get_filename_component(subdir ${rel} DIRECTORY)
    install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/${rel}
      DESTINATION ${destination}/${subdir} COMPONENT ${component} EXCLUDE_FROM_ALL)
  endforeach()
endfunction()
aerolpv_install_python_package(${AEROLPV_PYTHON_INSTALL_DIR} python)
# The .deb's copy (component deb-python, cmake/AerolpvPackaging.cmake): the
# system interpreter's directory under the packaging prefix /usr. It uses the
# data in /usr/share/aerolpv/data, found next to /usr/bin/python3.
aerolpv_install_python_package(lib/python3/dist-packages deb-python)
math(EXPR AEROLPV_PYTHON_NEXT_MINOR "${Python3_VERSION_MINOR} + 1")
set(AEROLPV_DEB_PYTHON_DEPENDS
  "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${AEROLPV_PYTHON_NEXT_MINOR}), python3-numpy"
  PARENT_SCOPE)

# A copy of the built-in data inside the package: found when neither
# $AEROLPV_DATA_DIR nor the source tree nor an installed data directory is.
# Not data/jsbsim (third-party files under their own licences, docs/licences.md).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/
  DESTINATION ${AEROLPV_PYTHON_INSTALL_DIR}/aerolpv/data COMPONENT python EXCLUDE_FROM_ALL
  PATTERN jsbsim EXCLUDE)
