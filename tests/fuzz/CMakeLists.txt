# Fuzz targets, one per parser and decoder (docs/faults.md). Two ways to build them:
# - ILDVS_FUZZ=ON with clang (tools/fuzz): libFuzzer, every project target instrumented for coverage; each
#   target also runs as a ctest for ILDVS_FUZZ_RUNS executions from its seed corpus, under ASan and UBSan.
# - otherwise (any compiler, the ASan/UBSan tree of CI included): a standalone driver replays the committed
#   corpus, seeds and every crash ever found, as one ctest per target.
set(ILDVS_FUZZ_RUNS 20000 CACHE STRING "libFuzzer executions per target in each fuzz ctest (ILDVS_FUZZ=ON)")

function(ildvs_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  set(target fuzz_${name})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(ILDVS_FUZZ)
    ildvs_executable(${target} SOURCES ${target}.cpp DEPS ${ARG_DEPS})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    # New inputs go to a scratch directory of the build, never into the committed corpus. Fixed seed:
    # the same executions on every run.
    add_test(NAME ${target}
             COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1
                     sh -c "rm -rf new crash-* leak-* timeout-* oom-* && mkdir -p new && exec \"$0\" new \"$1\" -seed=1 -runs=$2 -max_len=8192 -rss_limit_mb=1024 -timeout=10"
                     $<TARGET_FILE:${target}> ${corpus} ${ILDVS_FUZZ_RUNS})
    set_tests_properties(${target} PROPERTIES LABELS fuzz WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${target}.work)
    file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${target}.work)
  else()
    ildvs_executable(${target} SOURCES ${target}.cpp standalone_main.cpp DEPS ${ARG_DEPS})
    add_test(NAME ${target}_corpus COMMAND ${target} ${corpus})
    set_tests_properties(${target}_corpus PROPERTIES LABELS unit)
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
endfunction()

ildvs_fuzz_target(model_file DEPS ildvs_node)
ildvs_fuzz_target(demo_csv DEPS ildvs_node_train)
ildvs_fuzz_target(recording DEPS ildvs_dds)
ildvs_fuzz_target(dbc DEPS ildvs_bus)
ildvs_fuzz_target(bus_feedback DEPS ildvs_bus ildvs_bus_io ildvs_kinematics)
ildvs_fuzz_target(command DEPS ildvs_command)
ildvs_fuzz_target(features DEPS ildvs_controld_shell)
ildvs_fuzz_target(config_yaml DEPS ildvs_controld_shell ildvs_perception ildvs_sim_scene ildvs_bus_io)
ildvs_fuzz_target(detector_output DEPS ildvs_vision)

# The binary seeds, made with the project's encoders: cmake --build B --target fuzz_seed_writer, then
# B/tests/fuzz/fuzz_seed_writer tests/fuzz/corpus
ildvs_executable(fuzz_seed_writer SOURCES seed_writer.cpp DEPS ildvs_node ildvs_dds ildvs_bus ildvs_bus_io)
target_include_directories(fuzz_seed_writer PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(fuzz_seed_writer PROPERTIES EXCLUDE_FROM_ALL ON)
