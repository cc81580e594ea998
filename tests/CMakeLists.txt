find_package(GTest REQUIRED)
include(GoogleTest)

# ildvs_test(<name> SOURCES ... DEPS ...): one gtest executable, its cases registered with ctest one by one.
function(ildvs_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  ildvs_executable(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(unit)
add_subdirectory(integration)
if(ILDVS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(perception)
