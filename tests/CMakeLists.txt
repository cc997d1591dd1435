# SPDX-License-Identifier: Apache-2.0
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
include(GoogleTest)

# Every tests/<area>/*_test.cc goes into one GoogleTest binary; ctest lists
# each TEST separately. Tests read only files inside the repository.
file(GLOB_RECURSE AEROLPV_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
list(FILTER AEROLPV_TEST_SOURCES EXCLUDE REGEX "/fuzz/")
file(GLOB AEROLPV_TEST_UTIL_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/test_utilities/*.cc)
add_executable(aerolpv_tests ${AEROLPV_TEST_SOURCES} ${AEROLPV_TEST_UTIL_SOURCES})
target_link_libraries(aerolpv_tests PRIVATE aerolpv aerolpv_studies GTest::gtest GTest::gtest_main GTest::gmock
  rapidcheck OpenMP::OpenMP_CXX)
target_include_directories(aerolpv_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(aerolpv_tests PRIVATE ${AEROLPV_WARNINGS})
aerolpv_precompile(aerolpv_tests <filesystem> <fstream> <random> <gtest/gtest.h> <gmock/gmock.h>)
target_compile_definitions(aerolpv_tests PRIVATE
  AEROLPV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  AEROLPV_TEST_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  AEROLPV_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  AEROLPV_CLI_PATH="$<TARGET_FILE:aerolpv_cli>")
add_dependencies(aerolpv_tests aerolpv_cli)
if(AEROLPV_SANITIZE)
  target_compile_definitions(aerolpv_tests PRIVATE AEROLPV_SANITIZED=1)
endif()
if(AEROLPV_BUILD_PYTHON)  # the build tree has python/aerolpv (plotting must work)
  target_compile_definitions(aerolpv_tests PRIVATE AEROLPV_TEST_HAVE_PYTHON=1)
endif()
gtest_discover_tests(aerolpv_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Python tests (tests/python, pytest) against the in-tree build of the
# package (build/python), never an installed copy. One rule for skips (C++,
# Python and scripts alike; docs/validation.md "Skips"): a test that needs a
# missing tool (octave, csdp, cvxopt, chromium) skips with its reason, except
# under CI (the environment variable CI set, to any value), where it fails.
# -rsx prints every skip's and expected failure's reason in pytest's summary.
if(AEROLPV_BUILD_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_test(NAME python_tests
    COMMAND /usr/bin/python3 -m pytest -q -rsx -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python_tests PROPERTIES
    TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;AEROLPV_CLI=$<TARGET_FILE:aerolpv_cli>;AEROLPV_DATA_DIR=${CMAKE_SOURCE_DIR}/data;MPLBACKEND=Agg;MPLCONFIGDIR=${CMAKE_BINARY_DIR}/python/mplconfig;PYTHONDONTWRITEBYTECODE=1")
  # The CR-2144 corrections refitted through the in-tree package and compared
  # with data/b747/corrections (exit 1 on a node difference > 5e-5); about 2 s.
  add_test(NAME fit_corrections_check
    COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/fit_corrections.py --check --quiet)
  set_tests_properties(fit_corrections_check PROPERTIES
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()

# No test that cannot fail (issue 28): every TEST/TEST_F/TEST_P/property body
# in tests/**/*.cc and every test_* function in tests/python and
# tests/packaging has an assertion (or an asserting helper, or a documented
# "no assertion: <why>" comment), and no test writes to a fixed temporary path;
# the checker first checks itself on known good and bad cases. About 1 s.
add_test(NAME test_assertions COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_test_assertions.py ${PROJECT_SOURCE_DIR})

# No two folders of the library include each other (issue 11), and no library
# folder includes studies/.
add_test(NAME include_cycles COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_include_cycles.py ${PROJECT_SOURCE_DIR})
# The generic library includes no aircraft data code (scripts/check_layering.py).
add_test(NAME layering COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layering.py ${PROJECT_SOURCE_DIR})

# The reproduction report opens in headless Chromium with all figures loaded
# (scripts/check_report_html.py; 77 = no chromium, a skip -- a failure under CI).
add_test(NAME reproduce_report_html COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_report_html.py --aerolpv $<TARGET_FILE:aerolpv_cli>)
set_tests_properties(reproduce_report_html PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)

# Packaging (tests/packaging, pytest): one version everywhere; the CMake
# package used by a downstream project (examples/cmake_downstream) from a
# temporary install; the .deb built by cpack from this build tree, inspected,
# checked by lintian, installed into a scratch dpkg root and unpacked into a
# temporary root (these need the Python package); the SPDX line of every
# source file; scripts/setup.sh against the dependencies the tree declares.
set(AEROLPV_PACKAGING_TESTS spdx setup_packages)
if(AEROLPV_BUILD_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  list(APPEND AEROLPV_PACKAGING_TESTS version downstream deb)
endif()
foreach(name IN LISTS AEROLPV_PACKAGING_TESTS)
  add_test(NAME packaging_${name}
    COMMAND /usr/bin/python3 -m pytest -q -rsx -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/packaging/test_${name}.py)
  set_tests_properties(packaging_${name} PROPERTIES
    TIMEOUT 900
    ENVIRONMENT "AEROLPV_SOURCE_DIR=${PROJECT_SOURCE_DIR};AEROLPV_BUILD_DIR=${PROJECT_BINARY_DIR};AEROLPV_CLI=$<TARGET_FILE:aerolpv_cli>;PYTHONPATH=${PROJECT_BINARY_DIR}/python;AEROLPV_DATA_DIR=${PROJECT_SOURCE_DIR}/data;MPLBACKEND=Agg;MPLCONFIGDIR=${PROJECT_BINARY_DIR}/python/mplconfig;PYTHONDONTWRITEBYTECODE=1")
endforeach()
