# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets for every parser of outside input (docs/reliability.md).
# Used when the top level is configured with -DAEROLPV_FUZZ=ON and clang:
#
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DAEROLPV_FUZZ=ON -DAEROLPV_SANITIZE=ON
#
# Only the parser sources carry coverage instrumentation
# (-fsanitize=fuzzer-no-link), so the rest of the library and the tests stay
# uninstrumented. With AEROLPV_SANITIZE (scripts/test_sanitizers.sh) the
# library itself is already sanitized: the parser sources get the flag as a
# source property of the library target and every target links the library,
# so nothing is compiled twice. Without it, the parser sources are compiled a
# second time, into small sanitized and instrumented libraries. Each target
# fuzz_<name> has a seed corpus in corpus/<name>/.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "AEROLPV_FUZZ=ON needs clang (libFuzzer); configure with CXX=clang++")
endif()

set(AEROLPV_FUZZ_SAN)
if(NOT AEROLPV_SANITIZE)
  set(AEROLPV_FUZZ_SAN -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
endif()

# The parsers of outside input; each file only depends on headers.
set(AEROLPV_FUZZ_PARSER_SOURCES
  ${PROJECT_SOURCE_DIR}/src/tables/table_csv.cc
  ${PROJECT_SOURCE_DIR}/src/aircraft/aircraft_loader.cc
  ${PROJECT_SOURCE_DIR}/src/sim/signals.cc)
set(AEROLPV_FUZZ_HAVE_RANGE OFF)
if(EXISTS ${PROJECT_SOURCE_DIR}/src/trim/grid_range.cc AND
   EXISTS ${PROJECT_SOURCE_DIR}/include/aerolpv/trim/grid_range.h)
  list(APPEND AEROLPV_FUZZ_PARSER_SOURCES ${PROJECT_SOURCE_DIR}/src/trim/grid_range.cc)
  set(AEROLPV_FUZZ_HAVE_RANGE ON)
endif()

set(AEROLPV_FUZZ_TARGETS table1d_csv table2d_csv aircraft_json signal_csv input_specs)
if(AEROLPV_FUZZ_HAVE_RANGE)
  list(APPEND AEROLPV_FUZZ_TARGETS grid_range)
endif()
# The readers of LPV exports (JSON and .mat) sit in files that also build
# exports from the models; their targets need the whole library.
list(APPEND AEROLPV_FUZZ_TARGETS lpv_export_json lpv_mat)
set(AEROLPV_FUZZ_EXPORT_SOURCES
  ${PROJECT_SOURCE_DIR}/src/io/lpv_export.cc ${PROJECT_SOURCE_DIR}/src/io/mat_export.cc
  ${PROJECT_SOURCE_DIR}/src/io/mat_file.cc)
# The LPV input files (issue 25): the system file (.json and .mat, also the
# controller file) and the synthesis problem; whole library too.
list(APPEND AEROLPV_FUZZ_TARGETS lpv_system_json lpv_system_mat synthesis_problem)
set(AEROLPV_FUZZ_LPV_SOURCES
  ${PROJECT_SOURCE_DIR}/src/lpv/lpv_system_file.cc ${PROJECT_SOURCE_DIR}/src/lpv/synthesis_problem.cc)
# The JSBSim aircraft importer (issue 23): its XML reader, properties,
# function compiler and loader; it builds expression graphs, so whole library.
list(APPEND AEROLPV_FUZZ_TARGETS jsbsim_xml)
set(AEROLPV_FUZZ_JSBSIM_SOURCES
  ${PROJECT_SOURCE_DIR}/src/aircraft/jsbsim/jsbsim_loader.cc ${PROJECT_SOURCE_DIR}/src/aircraft/jsbsim/xml_file.cc
  ${PROJECT_SOURCE_DIR}/src/aircraft/jsbsim/function_compiler.cc ${PROJECT_SOURCE_DIR}/src/aircraft/jsbsim/properties.cc)

if(AEROLPV_SANITIZE)
  # The sanitized library's own objects: the parser and export-reader
  # sources get the coverage instrumentation there (a source property also
  # keeps them out of unity batches), and every target links the library.
  # clang refuses a precompiled header built without the flag, so these
  # thirteen files also skip the library's PCH.
  set_property(SOURCE ${AEROLPV_FUZZ_PARSER_SOURCES} ${AEROLPV_FUZZ_EXPORT_SOURCES} ${AEROLPV_FUZZ_LPV_SOURCES}
    ${AEROLPV_FUZZ_JSBSIM_SOURCES}
    TARGET_DIRECTORY aerolpv APPEND PROPERTY COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  set_property(SOURCE ${AEROLPV_FUZZ_PARSER_SOURCES} ${AEROLPV_FUZZ_EXPORT_SOURCES} ${AEROLPV_FUZZ_LPV_SOURCES}
    ${AEROLPV_FUZZ_JSBSIM_SOURCES}
    TARGET_DIRECTORY aerolpv PROPERTY SKIP_PRECOMPILE_HEADERS ON)
  set(AEROLPV_FUZZ_LINK_DEFAULT aerolpv)
else()
  add_library(aerolpv_fuzz_parsers STATIC ${AEROLPV_FUZZ_PARSER_SOURCES})
  target_include_directories(aerolpv_fuzz_parsers PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(aerolpv_fuzz_parsers PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json)
  target_compile_options(aerolpv_fuzz_parsers PUBLIC ${AEROLPV_FUZZ_SAN} -g
    PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(aerolpv_fuzz_parsers PUBLIC ${AEROLPV_FUZZ_SAN})
  target_compile_definitions(aerolpv_fuzz_parsers PRIVATE
    AEROLPV_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    AEROLPV_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/aerolpv/data")
  # The export readers: an instrumented copy of the three io files before the
  # whole library (the linker takes those symbols from the first archive
  # that has them).
  add_library(aerolpv_fuzz_export STATIC ${AEROLPV_FUZZ_EXPORT_SOURCES})
  target_include_directories(aerolpv_fuzz_export PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(aerolpv_fuzz_export PUBLIC aerolpv_fuzz_parsers aerolpv PkgConfig::MATIO)
  target_compile_options(aerolpv_fuzz_export PRIVATE -fsanitize=fuzzer-no-link)
  set(AEROLPV_FUZZ_LINK_DEFAULT aerolpv_fuzz_parsers)
  set(AEROLPV_FUZZ_LINK_lpv_export_json aerolpv_fuzz_export)
  set(AEROLPV_FUZZ_LINK_lpv_mat aerolpv_fuzz_export)
  add_library(aerolpv_fuzz_lpv STATIC ${AEROLPV_FUZZ_LPV_SOURCES})
  target_include_directories(aerolpv_fuzz_lpv PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(aerolpv_fuzz_lpv PUBLIC aerolpv_fuzz_export)
  target_compile_options(aerolpv_fuzz_lpv PRIVATE -fsanitize=fuzzer-no-link)
  foreach(name lpv_system_json lpv_system_mat synthesis_problem)
    set(AEROLPV_FUZZ_LINK_${name} aerolpv_fuzz_lpv)
  endforeach()
  # The importer: an instrumented copy before the whole library, whose own
  # copies of these four files are kept out of its unity batches (a batch
  # holding them and other sources would be pulled in too: duplicate symbols).
  set_property(SOURCE ${AEROLPV_FUZZ_JSBSIM_SOURCES}
    TARGET_DIRECTORY aerolpv PROPERTY SKIP_UNITY_BUILD_INCLUSION ON)
  add_library(aerolpv_fuzz_jsbsim STATIC ${AEROLPV_FUZZ_JSBSIM_SOURCES})
  target_include_directories(aerolpv_fuzz_jsbsim PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(aerolpv_fuzz_jsbsim PUBLIC aerolpv_fuzz_parsers aerolpv pugixml::pugixml)
  target_compile_options(aerolpv_fuzz_jsbsim PRIVATE -fsanitize=fuzzer-no-link)
  set(AEROLPV_FUZZ_LINK_jsbsim_xml aerolpv_fuzz_jsbsim)
endif()

foreach(name IN LISTS AEROLPV_FUZZ_TARGETS)
  add_executable(fuzz_${name} fuzz_${name}.cc)
  if(DEFINED AEROLPV_FUZZ_LINK_${name})
    target_link_libraries(fuzz_${name} PRIVATE ${AEROLPV_FUZZ_LINK_${name}})
  else()
    target_link_libraries(fuzz_${name} PRIVATE ${AEROLPV_FUZZ_LINK_DEFAULT})
  endif()
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE
    AEROLPV_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endforeach()
# `ninja aerolpv_fuzz` builds every target.
add_custom_target(aerolpv_fuzz)
foreach(name IN LISTS AEROLPV_FUZZ_TARGETS)
  add_dependencies(aerolpv_fuzz fuzz_${name})
endforeach()
# The list of targets, for scripts/test_sanitizers.sh and scripts/fuzz_long.sh.
file(WRITE ${CMAKE_BINARY_DIR}/fuzz_targets.txt "")
foreach(name IN LISTS AEROLPV_FUZZ_TARGETS)
  file(APPEND ${CMAKE_BINARY_DIR}/fuzz_targets.txt "${name}\n")
endforeach()
