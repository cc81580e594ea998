# Unit tests of the functional core: no processes, no I/O.
ildvs_test(test_core
  SOURCES vs_law_test.cpp interaction_test.cpp so3_test.cpp frames_test.cpp box_features_test.cpp schemes_test.cpp
          feature_transport_test.cpp
  DEPS ildvs_core LABELS unit)
# The strict YAML reader's typed getters, the printers' helpers and where the configuration directory is.
ildvs_test(test_config SOURCES config_getters_test.cpp DEPS ildvs_config LABELS unit)
target_compile_definitions(test_config PRIVATE ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config"
  ILDVS_INSTALLED_CONFIG_DIR="${ILDVS_CONFIG_DIR}")
# Each schema's printer against its reader on the shipped configs, and `ildvs demo`'s run configs through the schemas.
ildvs_test(test_config_roundtrip SOURCES config_roundtrip_test.cpp demo_configs_test.cpp DEPS ildvs_closed_loop_runs
           LABELS unit)
target_compile_definitions(test_config_roundtrip PRIVATE ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(test_config_roundtrip PRIVATE ${PROJECT_SOURCE_DIR}/tests)
ildvs_test(test_eval SOURCES eval_test.cpp DEPS ildvs_eval LABELS unit)
ildvs_test(test_plot SOURCES plot_file_test.cpp DEPS ildvs_plot ildvs_test_headers opencv_imgcodecs LABELS unit)
ildvs_test(test_sim SOURCES closed_loop_test.cpp scene_fit_test.cpp DEPS ildvs_sim LABELS unit)
# The simulated camera: scene geometry against hand-computed projections, rendered pixels against it.
ildvs_test(test_sim_render SOURCES sim_scene_test.cpp DEPS ildvs_sim_render opencv_imgproc LABELS unit)
# The world files: the cup's schema, and the shipped worlds against the shipped demonstrations.
ildvs_test(test_sim_worlds SOURCES sim_worlds_test.cpp DEPS ildvs_sim_scene ildvs_demo LABELS unit)
target_compile_definitions(test_sim_worlds PRIVATE ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ildvs_test(test_ipc SOURCES triple_buffer_test.cpp spsc_ring_test.cpp DEPS ildvs_ipc Threads::Threads LABELS unit)
ildvs_test(test_safety SOURCES safety_gate_test.cpp DEPS ildvs_safety LABELS unit)
ildvs_test(test_control SOURCES feature_screen_test.cpp controller_test.cpp pose_history_test.cpp DEPS ildvs_control ildvs_bus ildvs_sim
           LABELS unit)
ildvs_test(test_command SOURCES command_test.cpp DEPS ildvs_command LABELS unit)
ildvs_test(test_command_authority SOURCES command_authority_test.cpp DEPS ildvs_command LABELS unit)
# In-process DDS on loopback (each test on a domain of its own): the RAII layer, topics, QoS.
ildvs_test(test_dds_layer SOURCES dds_layer_test.cpp DEPS ildvs_dds LABELS unit)
target_include_directories(test_dds_layer PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(test_dds_layer PRIVATE ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
ildvs_test(test_dds_schema SOURCES dds_schema_test.cpp DEPS ildvs_dds LABELS unit)
target_compile_definitions(test_dds_schema PRIVATE ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# GCC 12 reports a false -Wmaybe-uninitialized inside <regex> (std::function in _NFA) under -fsanitize=address.
target_compile_options(test_dds_schema PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
ildvs_test(test_dds_json SOURCES dds_json_test.cpp DEPS ildvs_dds LABELS unit)
target_include_directories(test_dds_json PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The one mapping between the wire and the value types: features samples (and their JSON), status codes.
ildvs_test(test_wire SOURCES features_wire_test.cpp status_codes_test.cpp DEPS ildvs_wire LABELS unit)
target_include_directories(test_wire PRIVATE ${PROJECT_SOURCE_DIR}/tests)
ildvs_test(test_dds_files SOURCES dds_files_test.cpp DEPS ildvs_dds LABELS unit)
ildvs_test(test_dds_security SOURCES dds_security_test.cpp DEPS ildvs_dds LABELS unit)
target_compile_definitions(test_dds_security PRIVATE ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
target_compile_definitions(test_dds_files PRIVATE ILDVS_TEST_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
# NODE inference: model file, state map and integrator; the allocation test has its own binary (it interposes malloc).
ildvs_test(test_node SOURCES node_model_test.cpp node_integrator_test.cpp node_envelope_test.cpp DEPS ildvs_node LABELS unit)
ildvs_test(test_node_alloc SOURCES node_alloc_test.cpp alloc_counter.cpp DEPS ildvs_node LABELS unit)
ildvs_test(test_controld_shell SOURCES controld_rt_test.cpp alloc_counter.cpp DEPS ildvs_controld_shell ildvs_sim LABELS unit)
# The real-time set-up and absolute-time sleeps (shared/rt), the percentiles of every timing report (shared/stats).
ildvs_test(test_rt SOURCES rt_test.cpp DEPS ildvs_rt LABELS unit)
ildvs_test(test_stats SOURCES stats_test.cpp DEPS ildvs_stats LABELS unit)
# The child-process spawner of the tools and the integration tests (shared/process).
ildvs_test(test_process SOURCES process_test.cpp DEPS ildvs_process LABELS unit)
add_subdirectory(vision)
ildvs_test(ildvs_bus_unit_tests
  SOURCES bus_codec_test.cpp bus_load_test.cpp dbc_test.cpp bus_fault_names_test.cpp
  DEPS ildvs_bus
  LABELS unit)
target_compile_definitions(ildvs_bus_unit_tests PRIVATE ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ildvs_test(ildvs_kinematics_tests SOURCES kinematics_test.cpp DEPS ildvs_kinematics LABELS unit)
ildvs_test(ildvs_bus_engine_tests SOURCES bus_engine_test.cpp DEPS ildvs_bus ildvs_robot_sim ildvs_test_headers
  LABELS unit)
ildvs_test(ildvs_bus_alloc_tests SOURCES bus_alloc_test.cpp alloc_counter.cpp DEPS ildvs_bus ildvs_robot_sim LABELS unit)
ildvs_test(ildvs_bus_config_tests SOURCES bus_config_test.cpp DEPS ildvs_bus_io LABELS unit)
ildvs_test(ildvs_bus_udp_tests SOURCES bus_udp_transport_test.cpp DEPS ildvs_bus_io LABELS unit)
target_compile_definitions(ildvs_bus_config_tests PRIVATE ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The closed-loop demo's pure parts (run summary, task from demonstrations).
ildvs_test(test_demo SOURCES demo_summary_test.cpp demo_task_test.cpp DEPS ildvs_demo LABELS unit)
target_compile_definitions(test_demo PRIVATE ILDVS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# NODE training: kernels, exact gradient, Adam, worker pool, reproducibility, the robust recipe; demonstration
# loading; perturbed starts and robustness rollouts (with hand-built models).
ildvs_test(test_node_train SOURCES node_dense_test.cpp node_train_test.cpp node_demos_test.cpp node_robustness_test.cpp DEPS ildvs_node_train LABELS unit)
target_compile_definitions(test_node_train PRIVATE ILDVS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# NODE training on the shipped demonstrations, reduced schedule (a few seconds each on 2 cores), and a reduced
# robustness run from perturbed starts (boxes from the sim worlds in config/sim).
# The reduced training schedule (2 × 5000 iterations) is excluded from the sanitizer stage, where it takes minutes;
# the trainer's code paths run there through test_node_train's gradient and reproducibility cases.
ildvs_test(test_node_training SOURCES node_training_test.cpp DEPS ildvs_node_train ildvs_sim_scene LABELS training)
target_compile_definitions(test_node_training PRIVATE ILDVS_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  ILDVS_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
# The fault suite's motion judge (a pure function of status samples; tools/ildvs/fault).
ildvs_test(test_fault_motion SOURCES fault_motion_test.cpp DEPS ildvs_closed_loop_runs LABELS unit)
ildvs_test(test_evaluate_host_timing SOURCES evaluate_host_timing_test.cpp DEPS ildvs_closed_loop_runs LABELS unit)
