# Unit tests of the functional core: no processes, no I/O.
ildvs_test(test_core
  SOURCES test_vs_law.cpp test_interaction.cpp test_so3.cpp test_frames.cpp test_box_features.cpp test_schemes.cpp
  DEPS ildvs_core LABELS unit)
ildvs_test(test_sim SOURCES test_closed_loop.cpp DEPS ildvs_sim LABELS unit)
ildvs_test(ildvs_bus_unit_tests
  SOURCES bus_codec_test.cpp bus_load_test.cpp dbc_test.cpp
  DEPS ildvs_bus
  LABELS unit)
target_compile_definitions(ildvs_bus_unit_tests PRIVATE ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ildvs_test(ildvs_kinematics_tests SOURCES kinematics_test.cpp DEPS ildvs_kinematics LABELS unit)
ildvs_test(ildvs_bus_engine_tests SOURCES bus_engine_test.cpp DEPS ildvs_bus ildvs_robot_sim LABELS unit)
ildvs_test(ildvs_bus_alloc_tests SOURCES bus_alloc_test.cpp DEPS ildvs_bus ildvs_robot_sim LABELS unit)
ildvs_test(ildvs_bus_config_tests SOURCES bus_config_test.cpp DEPS ildvs_bus_io LABELS unit)
target_compile_definitions(ildvs_bus_config_tests PRIVATE ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
