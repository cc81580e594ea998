cmake_minimum_required(VERSION 3.25)
# idlc generates C, so the project needs both languages (docs/design.md §4.1).
project(ildvs VERSION 0.1.0 LANGUAGES C CXX)

option(ILDVS_BUILD_TESTS "Build the gtest suite" ON)
option(ILDVS_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(ILDVS_FUZZ "Build the fuzz targets with libFuzzer (clang only; tools/fuzz)" OFF)
set(ILDVS_SANITIZE "" CACHE STRING "Sanitizers for every project target: '', 'address,undefined' or 'thread'")
# Where the installed processes and tools read their configuration (cmake/IldvsInstall.cmake installs the rest).
set(ILDVS_CONFIG_DIR "/etc/ildvs" CACHE PATH "Configuration directory of an installed ildvs")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(IldvsDefaults)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio dnn)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(shared)
add_subdirectory(daemon)
add_subdirectory(perception_proc)
add_subdirectory(tools)

include(IldvsInstall)

if(ILDVS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
