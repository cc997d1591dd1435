# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(aerolpv VERSION 0.1.0 LANGUAGES CXX)

# aerolpv: nonlinear B747 longitudinal flight dynamics and quasi-LPV modelling.
# Layout: include/aerolpv/<area>/*.h (public API), src/<area>/*.cc (library),
# apps/aerolpv (CLI), tests/<area> (GoogleTest), bench (Google Benchmark).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AEROLPV_WERROR "Treat warnings as errors" OFF)
option(AEROLPV_BUILD_TESTS "Build the tests" ON)
option(AEROLPV_BUILD_BENCH "Build the benchmarks" ON)
option(AEROLPV_BUILD_PYTHON "Build the Python package" ON)
option(AEROLPV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AEROLPV_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(AEROLPV_PCH "Precompile the heavy third-party headers of each target (faster builds)" ON)
option(AEROLPV_UNITY_BUILD "Compile the sources of each target in batches (unity build; faster full builds)" ON)
set(AEROLPV_UNITY_BATCH_SIZE 8 CACHE STRING "Sources per unity batch (AEROLPV_UNITY_BUILD)")

# Debian's multiarch layout (lib/x86_64-linux-gnu) for every install prefix:
# GNUInstallDirs chooses it only for CMAKE_INSTALL_PREFIX=/usr, but the .deb
# (cmake/AerolpvPackaging.cmake) is packed from this build tree with its own
# prefix, so the default prefix /usr/local must give the same relative
# layout. /usr/local/lib/<triplet> is on Debian's linker and CMake search
# paths. A build tree configured before this took CMAKE_INSTALL_LIBDIR=lib
# from GNUInstallDirs (type PATH, no marker) and is moved over once; an
# explicit -DCMAKE_INSTALL_LIBDIR=... is kept.
if(CMAKE_LIBRARY_ARCHITECTURE AND EXISTS /etc/debian_version)
  get_property(_aerolpv_libdir_type CACHE CMAKE_INSTALL_LIBDIR PROPERTY TYPE)
  if(NOT DEFINED CACHE{CMAKE_INSTALL_LIBDIR}
     OR (NOT AEROLPV_MULTIARCH_LIBDIR AND _aerolpv_libdir_type STREQUAL "PATH" AND CMAKE_INSTALL_LIBDIR STREQUAL "lib"))
    set(CMAKE_INSTALL_LIBDIR "lib/${CMAKE_LIBRARY_ARCHITECTURE}" CACHE PATH
        "Object code libraries (Debian multiarch: lib/<triplet>)" FORCE)
  endif()
  set(AEROLPV_MULTIARCH_LIBDIR ON CACHE INTERNAL "CMAKE_INSTALL_LIBDIR defaults to lib/<triplet>")
  unset(_aerolpv_libdir_type)
endif()
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
# DSDP 5.8 (libdsdp-dev): the SDP solver behind sdp/ (no pkg-config file or
# CMake package in Debian, so found by name).
# pugixml (libpugixml-dev, MIT): the XML parser of the JSBSim aircraft importer.
find_package(pugixml 1.11 REQUIRED)
# zlib (zlib1g-dev, which libmatio-dev needs anyway): inflating a .mat file's
# compressed variables to check their structure before matio reads them.
find_package(ZLIB REQUIRED)
find_path(DSDP_INCLUDE_DIR dsdp/dsdp5.h REQUIRED)
find_library(DSDP_LIBRARY dsdp REQUIRED)

set(AEROLPV_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(AEROLPV_WERROR)
  list(APPEND AEROLPV_WARNINGS -Werror)
endif()

if(AEROLPV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Precompiled headers: the third-party headers almost every translation unit
# parses again (Eigen with AutoDiff, nlohmann/json, fmt, and per target
# CLI11, GoogleTest, Google Benchmark) are parsed once per target. Only
# system headers: a project header in a PCH would rebuild everything when it
# changes. AEROLPV_PCH=OFF gives the plain build.
set(AEROLPV_PCH_COMMON <vector> <string> <memory> <optional> <algorithm> <cmath> <sstream>
  <Eigen/Core> <unsupported/Eigen/AutoDiff> <fmt/format.h> <nlohmann/json.hpp>)
function(aerolpv_precompile target)
  if(AEROLPV_PCH)
    target_precompile_headers(${target} PRIVATE ${AEROLPV_PCH_COMMON} ${ARGN})
  endif()
endfunction()

# Unity build: each target's sources are compiled in batches of
# AEROLPV_UNITY_BATCH_SIZE, one translation unit per batch. The templates
# that nearly every file instantiates (Eigen's products and kernels,
# nlohmann/json, fmt, std containers, GoogleTest) are then compiled once per
# batch instead of once per file: about two thirds of the inline/template code
# in the objects of a file-by-file build were duplicates (docs/performance.md,
# "CI time"). Files in a batch share one scope, so names in anonymous
# namespaces must be unique per target. AEROLPV_UNITY_BUILD=OFF compiles file
# by file (quicker incremental rebuilds of one file).
if(AEROLPV_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${AEROLPV_UNITY_BATCH_SIZE})
endif()

# ---------------------------------------------------------------- library
file(GLOB_RECURSE AEROLPV_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cc)
# The interior-point SDP solver's inner loops stay a translation unit of
# their own (not batched with unrelated code by the unity build).
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/sdp/interior_point.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_library(aerolpv ${AEROLPV_SOURCES})
add_library(aerolpv::aerolpv ALIAS aerolpv)
# aerolpv/version.h, generated from project(VERSION): the one version string.
configure_file(cmake/version.h.in ${PROJECT_BINARY_DIR}/include/aerolpv/version.h @ONLY)
target_include_directories(aerolpv PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(aerolpv PUBLIC cxx_std_20)
target_link_libraries(aerolpv
  PUBLIC Eigen3::Eigen Boost::headers fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE OpenMP::OpenMP_CXX PkgConfig::CLP PkgConfig::MATIO pugixml::pugixml ZLIB::ZLIB ${DSDP_LIBRARY})
target_include_directories(aerolpv SYSTEM PRIVATE ${DSDP_INCLUDE_DIR})
target_compile_options(aerolpv PRIVATE ${AEROLPV_WARNINGS})
aerolpv_precompile(aerolpv)
set_target_properties(aerolpv PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Where the built-in aircraft data is found: the source tree (for the build
# tree and tests) and the install prefix (for an installed aerolpv).
target_compile_definitions(aerolpv PRIVATE
  AEROLPV_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  AEROLPV_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/aerolpv/data")

# ---------------------------------------------------------------- CLI
# Studies (clients of the library, not part of it): studies/<name>/*.cc,
# included as "<name>/<file>.h". Linked into the CLI, the tests and the
# Python module; not installed as a library.
file(GLOB AEROLPV_STUDY_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/studies/*/*.cc)
add_library(aerolpv_studies STATIC ${AEROLPV_STUDY_SOURCES})
target_include_directories(aerolpv_studies PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/studies>)
target_link_libraries(aerolpv_studies PUBLIC aerolpv PRIVATE OpenMP::OpenMP_CXX)
target_compile_options(aerolpv_studies PRIVATE ${AEROLPV_WARNINGS})
set_target_properties(aerolpv_studies PROPERTIES POSITION_INDEPENDENT_CODE ON)
aerolpv_precompile(aerolpv_studies)

file(GLOB AEROLPV_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/aerolpv/*.cc)
add_executable(aerolpv_cli ${AEROLPV_CLI_SOURCES})
set_target_properties(aerolpv_cli PROPERTIES OUTPUT_NAME aerolpv)
target_link_libraries(aerolpv_cli PRIVATE aerolpv aerolpv_studies CLI11::CLI11 OpenMP::OpenMP_CXX)
target_compile_options(aerolpv_cli PRIVATE ${AEROLPV_WARNINGS})
aerolpv_precompile(aerolpv_cli <iostream> <filesystem> <CLI/CLI.hpp>)

# Install rules and the CMake package (find_package(aerolpv)).
include(cmake/AerolpvInstall.cmake)
# Man pages and bash completion, generated from the CLI's own --help.
include(cmake/AerolpvCliDocs.cmake)

# ---------------------------------------------------------------- tests
if(AEROLPV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AEROLPV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(AEROLPV_BUILD_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
if(AEROLPV_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# The Debian package (cpack -G DEB), after every install rule.
include(cmake/AerolpvPackaging.cmake)
