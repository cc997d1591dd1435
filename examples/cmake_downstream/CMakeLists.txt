# SPDX-License-Identifier: Apache-2.0
# A project outside the aerolpv source tree that uses an installed aerolpv
# through its CMake package (docs/installing.md):
#
#   cmake -S examples/cmake_downstream -B /tmp/trim_modes -DCMAKE_PREFIX_PATH=<aerolpv prefix>
#   cmake --build /tmp/trim_modes && /tmp/trim_modes/trim_modes
#
# Built and run against a temporary install by tests/packaging/test_downstream.py.
cmake_minimum_required(VERSION 3.25)
project(aerolpv_trim_modes LANGUAGES CXX)

find_package(aerolpv 0.1 REQUIRED)

add_executable(trim_modes trim_modes.cc)
target_link_libraries(trim_modes PRIVATE aerolpv::aerolpv)
# The installed data (aerolpv_DATA_DIR, set by aerolpvConfig.cmake): this
# program is not installed under aerolpv's prefix, so the library could not
# find the data next to it.
target_compile_definitions(trim_modes PRIVATE TRIM_MODES_DATA_DIR="${aerolpv_DATA_DIR}")
