# Project-wide compile settings, applied per target so generated code (idlc) keeps its own flags.

if(ILDVS_SANITIZE)
  string(REPLACE "," ";" _ildvs_sanitizers "${ILDVS_SANITIZE}")
  foreach(_s IN LISTS _ildvs_sanitizers)
    if(NOT _s MATCHES "^(address|undefined|thread|leak)$")
      message(FATAL_ERROR "ILDVS_SANITIZE: unknown sanitizer '${_s}' (use address,undefined or thread)")
    endif()
  endforeach()
  # Sanitizers apply to everything we compile and link, generated code included, or reports are incomplete.
  add_compile_options(-fsanitize=${ILDVS_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${ILDVS_SANITIZE})
endif()

# libFuzzer: coverage instrumentation on everything the fuzz targets link (tests/fuzz/CMakeLists.txt).
if(ILDVS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ILDVS_FUZZ needs clang (e.g. CXX=clang++-14 CC=clang-14); this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Debug information: line tables only (-g1) unless asked for more. Backtraces, perf and sanitizer reports keep
# file:line; full -g makes a clean build about 40 % slower on the 2-core machines, where CI builds the tree twice.
# The later -g1 on the command line overrides the build type's -g.
option(ILDVS_FULL_DEBUG_INFO "Full -g debug information (variables, types) instead of line tables" OFF)
if(NOT ILDVS_FULL_DEBUG_INFO)
  add_compile_options($<$<CONFIG:RelWithDebInfo,Debug>:-g1>)
endif()

# ildvs_defaults(<target>): C++20 and -Wall -Wextra -Werror on project code.
function(ildvs_defaults target)
  get_target_property(_type ${target} TYPE)
  if(_type STREQUAL "INTERFACE_LIBRARY")
    target_compile_features(${target} INTERFACE cxx_std_20)
    return()
  endif()
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic -Werror -Wshadow -Wnon-virtual-dtor -Wconversion
                              -Wno-sign-conversion>)
endfunction()

# ildvs_library(<name> [SOURCES ...] [DEPS ...]): a static library under shared/ whose headers are included as
# "<folder>/<header>.hpp" relative to shared/.
function(ildvs_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  if(ARG_SOURCES)
    add_library(${name} STATIC ${ARG_SOURCES})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR}/shared)
    target_link_libraries(${name} PUBLIC ${ARG_DEPS})
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR}/shared)
    target_link_libraries(${name} INTERFACE ${ARG_DEPS})
  endif()
  ildvs_defaults(${name})
endfunction()

# ildvs_executable(<name> SOURCES ... [DEPS ...])
function(ildvs_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  ildvs_defaults(${name})
endfunction()
