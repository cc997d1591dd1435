# SPDX-License-Identifier: Apache-2.0
find_package(benchmark REQUIRED)
file(GLOB AEROLPV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(AEROLPV_BENCH_SOURCES)
  add_executable(aerolpv_bench ${AEROLPV_BENCH_SOURCES})
  target_link_libraries(aerolpv_bench PRIVATE aerolpv aerolpv_studies benchmark::benchmark benchmark::benchmark_main OpenMP::OpenMP_CXX)
  target_compile_definitions(aerolpv_bench PRIVATE AEROLPV_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    AEROLPV_BENCH_FIXTURE_DIR="${PROJECT_SOURCE_DIR}/tests/fixtures")
  aerolpv_precompile(aerolpv_bench <benchmark/benchmark.h>)
endif()

# The SDP benchmark set (bench/sdp/bench_sdp_set.cc, docs/performance.md): a
# program of its own (it writes files and runs bench/sdp_cvxopt.py).
add_executable(aerolpv_bench_sdp ${CMAKE_CURRENT_SOURCE_DIR}/sdp/bench_sdp_set.cc)
target_link_libraries(aerolpv_bench_sdp PRIVATE aerolpv aerolpv_studies)
target_compile_options(aerolpv_bench_sdp PRIVATE ${AEROLPV_WARNINGS})
target_compile_definitions(aerolpv_bench_sdp PRIVATE AEROLPV_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
