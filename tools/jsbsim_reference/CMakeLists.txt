# SPDX-License-Identifier: Apache-2.0
#
# Standalone build of the JSBSim reference driver (issue 23). Not part of
# aerolpv's build or CI: the top-level CMakeLists.txt globs only src/,
# apps/, studies/, tests/, bench/ and python/.
#
# It links an already-built JSBSim static library; it does not build JSBSim
# (README.md says how that was done, in prose):
#   cmake -S tools/jsbsim_reference -B /tmp/jsbsim-ref-build \
#     -DJSBSIM_ROOT=/tmp/jsbsim-src -DJSBSIM_BUILD=/tmp/jsbsim-build
cmake_minimum_required(VERSION 3.18)
project(jsbsim_reference LANGUAGES CXX)

set(JSBSIM_ROOT "" CACHE PATH "JSBSim source tree (the folder holding src/FGFDMExec.h)")
set(JSBSIM_BUILD "" CACHE PATH "JSBSim build tree (the folder holding src/libJSBSim.a)")
if(NOT JSBSIM_ROOT OR NOT EXISTS "${JSBSIM_ROOT}/src/FGFDMExec.h")
  message(FATAL_ERROR "set JSBSIM_ROOT to a JSBSim source tree (src/FGFDMExec.h)")
endif()
find_library(JSBSIM_LIBRARY NAMES JSBSim libJSBSim
  PATHS "${JSBSIM_BUILD}/src" "${JSBSIM_BUILD}" NO_DEFAULT_PATH REQUIRED)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

add_executable(jsbsim_reference jsbsim_reference.cc)
target_include_directories(jsbsim_reference SYSTEM PRIVATE "${JSBSIM_ROOT}/src")
target_link_libraries(jsbsim_reference PRIVATE "${JSBSIM_LIBRARY}" m)
target_compile_options(jsbsim_reference PRIVATE -Wall -Wextra)
