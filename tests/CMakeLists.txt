find_package(GTest REQUIRED)
include(GoogleTest)

# ildvs_test(<name> SOURCES ... DEPS ...): one gtest executable, its cases registered with ctest one by one.
function(ildvs_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  ildvs_executable(${name} SOURCES ${ARG_SOURCES} DEPS ${ARG_DEPS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # gtest_discover_tests (CMake 3.25) flattens a list-valued property into key/value pairs, which would silently
  # drop every label but the first: allow exactly one.
  list(LENGTH ARG_LABELS _count)
  if(NOT _count EQUAL 1)
    message(FATAL_ERROR "ildvs_test(${name}): give exactly one label, got '${ARG_LABELS}'")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# Header-only helpers under tests/support/ for the tests that need nothing else from it.
add_library(ildvs_test_headers INTERFACE)
target_include_directories(ildvs_test_headers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(unit)
add_subdirectory(socketcan)
add_subdirectory(integration)
if(ILDVS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
add_subdirectory(perception)
add_subdirectory(fuzz)
