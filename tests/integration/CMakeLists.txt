# Integration tests: real processes (the `ildvs` tool, ildvs-controld, test fakes) over real Cyclone DDS on loopback,
# each test on a DDS domain of its own so they run in parallel with anything else on the host.
ildvs_library(ildvs_test_support SOURCES ${PROJECT_SOURCE_DIR}/tests/support/child_process.cpp DEPS ildvs_process)
target_include_directories(ildvs_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)

# A test fake of the controller's command/status side, for `ildvs topic pub` until ildvs-controld exists.
ildvs_executable(ildvs_test_fake_controller SOURCES fake_controller.cpp DEPS ildvs_dds ildvs_command)

ildvs_test(test_topic_tools SOURCES topic_tools_test.cpp DEPS ildvs_dds ildvs_test_support LABELS integration)
add_dependencies(test_topic_tools ildvs ildvs_test_fake_controller)
target_compile_definitions(test_topic_tools PRIVATE
  ILDVS_TOOL="$<TARGET_FILE:ildvs>"
  ILDVS_FAKE_CONTROLLER="$<TARGET_FILE:ildvs_test_fake_controller>"
  ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

# ildvs-controld with a scripted perception publisher (closed loop through DDS) and the test as operator.
# Its samples are the fault suite's scripted writer's (tools/ildvs/fault/scripted_features.hpp).
ildvs_executable(scripted_perception SOURCES scripted_perception.cpp
  DEPS ildvs_controld_shell ildvs_sim ildvs_cli ildvs_scripted_features)

function(ildvs_controld_test name)
  ildvs_test(${name} SOURCES ${ARGN} DEPS ildvs_dds ildvs_node ildvs_test_support yaml-cpp LABELS integration)
  target_compile_definitions(${name} PRIVATE
    ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
    ILDVS_CONTROLD="$<TARGET_FILE:ildvs-controld>"
    ILDVS_SCRIPTED_PERCEPTION="$<TARGET_FILE:scripted_perception>"
    ILDVS_SIMROBOT="$<TARGET_FILE:ildvs-simrobot>")
  add_dependencies(${name} ildvs-controld scripted_perception ildvs-simrobot)
endfunction()

ildvs_controld_test(test_controld_config controld_config_test.cpp)
ildvs_controld_test(test_controld_loop controld_loop_test.cpp)
ildvs_controld_test(test_controld_bus controld_bus_test.cpp)
target_link_libraries(test_controld_bus PRIVATE ildvs_bus_io)

# Real processes talking over the user-space UDP bus transport (the SocketCAN equivalent is tests/socketcan).
add_test(NAME bus_udp_exchange_and_faults
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bus_udp_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(bus_udp_exchange_and_faults PROPERTIES LABELS integration TIMEOUT 180)

# DDS Security: `ildvs security init/check` on real files (every problem check names), and the secured daemon
# against intruders and the legitimate roles over real DDS on a domain of the test's own.
add_test(NAME security_check
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/security_check_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(security_check PROPERTIES LABELS "integration;security" TIMEOUT 60)
add_test(NAME security_dds
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/security_dds_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(security_dds PROPERTIES LABELS "integration;security" TIMEOUT 120)

# `ildvs demo`: the built-in closed loop as real processes (sim camera, perception, DDS, controld, NODE).
add_test(NAME demo_closed_loop COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
# Not in the sanitizer stage (LABELS no_sanitizer): rendering and detection under ASan starve the 1 kHz loop of
# features; every process in it has its own sanitizer-covered tests.
set_tests_properties(demo_closed_loop PROPERTIES LABELS "integration;no_sanitizer" TIMEOUT 240)

# `ildvs fault run --quick`, one ctest a fault (fault.NAME), each against its own real processes: a fault that
# cannot be injected on this host (no vcan, no SCHED_FIFO) shows as skipped with its reason, never as passed.
# fault_suite checks that this list is `ildvs fault list --quick` and the command's bad input. Not under the
# sanitizers (LABELS no_sanitizer), like the demo: perception's rendering under ASan starves the features the
# rigs wait for. RUN_SERIAL: one rig at a time, none beside a training run (the verdicts hold under load, the
# timing bounds of the rigs are 250 ms; serial keeps the suite's wall time predictable).
set(ILDVS_QUICK_FAULTS
  features_nan features_inf box_out_of_range box_degenerate seq_duplicate seq_out_of_order sample_replayed
  stamp_old stamp_future seq_jump_ahead feature_storm second_writer features_stall
  perception_sigkill perception_sigstop perception_restart
  controller_stall_5ms controller_stall_50ms controller_stall_400ms rt_single_long_stall cpu_hog_rt
  command_storm_then_stop commands_invalid clock_step
  stop_stamped_old stop_stamped_future stop_from_unknown_sender signal_twice_during_ramp
  robot_feedback_loss robot_counter_corrupt robot_checksum_corrupt can_bus_off can_error_passive can_tx_queue_full
  startup_bad_config startup_corrupt_model recording_torn recording_disk_full)
foreach(fault IN LISTS ILDVS_QUICK_FAULTS)
  add_test(NAME fault.${fault}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fault_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${fault})
  set_tests_properties(fault.${fault} PROPERTIES LABELS "integration;no_sanitizer;fault" TIMEOUT 120
    RUN_SERIAL TRUE SKIP_RETURN_CODE 77)
endforeach()
add_test(NAME fault_suite
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fault_suite_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${ILDVS_QUICK_FAULTS})
set_tests_properties(fault_suite PROPERTIES LABELS "integration;fault" TIMEOUT 60)

# cmake --install into a staging root, then sysusers, tmpfiles, unit verification and the ExecStartPre checks there.
add_test(NAME installed_system
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(installed_system PROPERTIES LABELS "integration;install" TIMEOUT 120)

# systemd-analyze security --offline on the configured units (cmake --install's and the package's): at most 3.0.
add_test(NAME unit_exposure COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit_exposure_test.sh ${PROJECT_BINARY_DIR} 3.0)
set_tests_properties(unit_exposure PROPERTIES LABELS "integration;install;units" TIMEOUT 60)

# tools/package, then dpkg -i, the start checks as the service users, dpkg -r and dpkg -P on the local host (root
# only; skipped otherwise, exit 77). RUN_SERIAL: it installs into the real /usr and /etc. Not under the
# sanitizers: the package is the same whatever the build, and stripping ASan binaries proves nothing more.
add_test(NAME package_install_purge
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package_install_purge PROPERTIES LABELS "integration;package;no_sanitizer" TIMEOUT 240
  RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

# `ildvs evaluate`'s claims on the rendered sim, in process and over the real processes. One gtest process for
# every case (the NODE models are trained once, at its start), minutes long: not under the sanitizers.
ildvs_executable(test_evaluate SOURCES evaluate_test.cpp DEPS ildvs_closed_loop_runs ildvs_node_train GTest::gtest_main)
target_compile_definitions(test_evaluate PRIVATE
  ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ILDVS_TEST_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/evaluate_work"
  ILDVS_CONTROLD="$<TARGET_FILE:ildvs-controld>"
  ILDVS_PERCEPTION="$<TARGET_FILE:ildvs-perception>"
  ILDVS_SIMROBOT="$<TARGET_FILE:ildvs-simrobot>")
target_include_directories(test_evaluate PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_dependencies(test_evaluate ildvs-controld ildvs-perception ildvs-simrobot)
add_test(NAME evaluate_claims COMMAND test_evaluate)
set_tests_properties(evaluate_claims PROPERTIES LABELS "integration;no_sanitizer" TIMEOUT 1200)
