# Options and settings loading shared by the bus tools (ildvs bus-check, ildvs-simrobot); their RT scheduling
# is shared/rt's, as the daemon's.
add_library(ildvs_tool_bus STATIC common/bus_options.cpp)
target_include_directories(ildvs_tool_bus PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ildvs_tool_bus PUBLIC ildvs_bus_io ildvs_cli ildvs_rt ildvs_stats)
ildvs_defaults(ildvs_tool_bus)

# The DDS options every DDS tool shares (--dds-config, --domain, --identity): the `ildvs` commands and
# ildvs-dds-latency.
add_library(ildvs_tool_dds STATIC common/dds_options.cpp)
target_include_directories(ildvs_tool_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ildvs_tool_dds PUBLIC ildvs_dds ildvs_cli)
ildvs_defaults(ildvs_tool_dds)

# The fault suite's scripted features writer (ildvs/fault/scripted_features.hpp), also the integration tests'
# scripted perception's source of samples.
add_library(ildvs_scripted_features STATIC ildvs/fault/scripted_features.cpp)
target_include_directories(ildvs_scripted_features PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ildvs)
target_link_libraries(ildvs_scripted_features PUBLIC ildvs_dds ildvs_sim ildvs_core ildvs_rt ildvs_clock)
ildvs_defaults(ildvs_scripted_features)

# What the closed-loop commands (`ildvs demo`, `ildvs evaluate`) are built from, as a library the tests link
# too: run configs, the operator seat, process supervision, a live run over the real processes, the model
# cache, and the evaluation's plan, run modes and report.
add_library(ildvs_closed_loop_runs STATIC
  ildvs/runs/demo_configs.cpp ildvs/runs/demo_operator.cpp ildvs/runs/supervised_process.cpp
  ildvs/runs/live_run.cpp ildvs/runs/model_cache.cpp ildvs/topic/topic_common.cpp
  ildvs/evaluate/evaluate_config.cpp ildvs/evaluate/plan.cpp ildvs/evaluate/inprocess_run.cpp
  ildvs/evaluate/hil_run.cpp ildvs/evaluate/host_timing.cpp ildvs/evaluate/run_metrics.cpp ildvs/evaluate/report.cpp
  ildvs/fault/fault_rig.cpp ildvs/fault/motion_check.cpp
  ildvs/fault/fault_steps.cpp ildvs/fault/faults_features.cpp ildvs/fault/faults_processes.cpp
  ildvs/fault/faults_commands.cpp ildvs/fault/faults_stops.cpp ildvs/fault/faults_bus.cpp
  ildvs/fault/faults_files.cpp
  ildvs/fault/fault_catalog.cpp ildvs/fault/fault_report.cpp)
# Includes name their folder under ildvs/ ("runs/live_run.hpp", "evaluate/plan.hpp").
target_include_directories(ildvs_closed_loop_runs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ildvs)
target_link_libraries(ildvs_closed_loop_runs PUBLIC
  ildvs_eval ildvs_controld_config ildvs_controld_shell ildvs_perception_config ildvs_perception ildvs_demo ildvs_dds ildvs_wire ildvs_node ildvs_sim_scene ildvs_plot ildvs_fileio
  ildvs_safety ildvs_detector_faults_config ildvs_process ildvs_rt
  ildvs_cli ildvs_tool_dds ildvs_scripted_features yaml-cpp opencv_core)
ildvs_defaults(ildvs_closed_loop_runs)

# `ildvs security`: DDS Security set-ups (CA, identities, signed documents) with Debian's OpenSSL (libcrypto),
# as a library the tests of `check` link.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
add_library(ildvs_security_setup STATIC
  ildvs/security/pki.cpp ildvs/security/documents.cpp ildvs/security/setup_check.cpp
  ildvs/security/init.cpp ildvs/security/check.cpp)
target_include_directories(ildvs_security_setup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ildvs/security)
target_link_libraries(ildvs_security_setup PUBLIC OpenSSL::Crypto ildvs_dds ildvs_fileio ildvs_cli)
ildvs_defaults(ildvs_security_setup)

# The `ildvs` operator tool: one executable; the dispatcher (main, subcommands, verb_table) at the top of ildvs/,
# one folder per subcommand family (demo/, topic/, node/, sim/, bus/, evaluate/, fault/, security/), and runs/
# for what the closed-loop families share.
ildvs_executable(ildvs
  SOURCES ildvs/main.cpp ildvs/subcommands.cpp ildvs/verb_table.cpp
          ildvs/sim/cmd_sim.cpp ildvs/sim/cmd_fit_scene.cpp ildvs/bus/cmd_bus_check.cpp
          ildvs/topic/cmd_topic.cpp ildvs/topic/topic_list.cpp ildvs/topic/topic_echo.cpp ildvs/topic/topic_hz.cpp
          ildvs/topic/topic_record.cpp ildvs/topic/topic_pub.cpp
          ildvs/node/cmd_train.cpp ildvs/node/cmd_rollout.cpp ildvs/node/cmd_node_check.cpp ildvs/node/node_cli.cpp
          ildvs/node/node_plots.cpp
          ildvs/demo/cmd_demo.cpp ildvs/demo/demo_report.cpp ildvs/evaluate/cmd_evaluate.cpp
          ildvs/fault/cmd_fault.cpp ildvs/security/cmd_security.cpp
  DEPS ildvs_closed_loop_runs ildvs_security_setup ildvs_sim ildvs_cli ildvs_plot ildvs_dds ildvs_command ildvs_tool_bus
       ildvs_node_train ildvs_demo ildvs_sim_scene ildvs_camera_config yaml-cpp opencv_core opencv_imgproc
       opencv_imgcodecs)
# `ildvs demo` starts the two processes of this build and reads the checkout's data/ and config/.
target_compile_definitions(ildvs PRIVATE
  ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  ILDVS_CONTROLD_PATH="$<TARGET_FILE:ildvs-controld>"
  ILDVS_PERCEPTION_PATH="$<TARGET_FILE:ildvs-perception>"
  ILDVS_SIMROBOT_PATH="$<TARGET_FILE:ildvs-simrobot>")
add_dependencies(ildvs ildvs-controld ildvs-perception ildvs-simrobot)

# One-way features latency between two processes, for tools/scripts/bench-dds-latency.
ildvs_executable(ildvs-dds-latency SOURCES dds_latency/dds_latency.cpp
  DEPS ildvs_dds ildvs_cli ildvs_rt ildvs_stats ildvs_tool_dds)

# ildvs-simrobot: a simulated arm on the robot bus (both backends, both protocols, fault injection).
ildvs_executable(ildvs-simrobot SOURCES simrobot/main.cpp DEPS ildvs_tool_bus ildvs_robot_sim)
