# Integration tests: real processes (the `ildvs` tool, ildvs-controld, test fakes) over real Cyclone DDS on loopback,
# each test on a DDS domain of its own so they run in parallel with anything else on the host.
ildvs_library(ildvs_test_support SOURCES ${PROJECT_SOURCE_DIR}/tests/support/child_process.cpp)
target_include_directories(ildvs_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)

# A test fake of the controller's command/status side, for `ildvs topic pub` until ildvs-controld exists.
ildvs_executable(ildvs_test_fake_controller SOURCES fake_controller.cpp DEPS ildvs_dds ildvs_command)

ildvs_test(test_topic_tools SOURCES test_topic_tools.cpp DEPS ildvs_dds ildvs_test_support LABELS integration)
add_dependencies(test_topic_tools ildvs ildvs_test_fake_controller)
target_compile_definitions(test_topic_tools PRIVATE
  ILDVS_TOOL="$<TARGET_FILE:ildvs>"
  ILDVS_FAKE_CONTROLLER="$<TARGET_FILE:ildvs_test_fake_controller>"
  ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

# ildvs-controld with a scripted perception publisher (closed loop through DDS) and the test as operator.
ildvs_executable(scripted_perception SOURCES scripted_perception.cpp DEPS ildvs_controld_shell ildvs_sim ildvs_cli)

function(ildvs_controld_test name)
  ildvs_test(${name} SOURCES ${ARGN} DEPS ildvs_dds ildvs_node ildvs_test_support yaml-cpp LABELS integration)
  target_compile_definitions(${name} PRIVATE
    ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
    ILDVS_CONTROLD="$<TARGET_FILE:ildvs-controld>"
    ILDVS_SCRIPTED_PERCEPTION="$<TARGET_FILE:scripted_perception>")
  add_dependencies(${name} ildvs-controld scripted_perception)
endfunction()

ildvs_controld_test(test_controld_config test_controld_config.cpp)
ildvs_controld_test(test_controld_loop test_controld_loop.cpp)
