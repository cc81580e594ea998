# Integration tests: real processes (the `ildvs` tool, test fakes) over real Cyclone DDS on loopback, each test on a
# DDS domain of its own so they run in parallel with anything else on the host.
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
