# Integration tests: the real ildvs-controld, a scripted perception publisher and the test as operator, over
# real Cyclone DDS (each test process on a DDS domain of its own). Label: integration.
ildvs_executable(scripted_perception SOURCES scripted_perception.cpp DEPS ildvs_controld_shell ildvs_sim ildvs_cli)

function(ildvs_integration_test name)
  ildvs_test(${name} SOURCES ${ARGN} DEPS ildvs_dds ildvs_node yaml-cpp LABELS integration)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
    ILDVS_CONTROLD="$<TARGET_FILE:ildvs-controld>"
    ILDVS_SCRIPTED_PERCEPTION="$<TARGET_FILE:scripted_perception>")
  add_dependencies(${name} ildvs-controld scripted_perception)
endfunction()

ildvs_integration_test(test_controld_config test_controld_config.cpp)
ildvs_integration_test(test_controld_loop test_controld_loop.cpp)
