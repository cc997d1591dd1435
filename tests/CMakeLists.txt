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
target_link_libraries(aerolpv_tests PRIVATE aerolpv GTest::gtest GTest::gtest_main GTest::gmock
  rapidcheck OpenMP::OpenMP_CXX)
target_include_directories(aerolpv_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(aerolpv_tests PRIVATE ${AEROLPV_WARNINGS})
target_compile_definitions(aerolpv_tests PRIVATE
  AEROLPV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  AEROLPV_TEST_FIXTURE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
  AEROLPV_CLI_PATH="$<TARGET_FILE:aerolpv_cli>")
add_dependencies(aerolpv_tests aerolpv_cli)
gtest_discover_tests(aerolpv_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
