ildvs_test(ildvs_bus_unit_tests
  SOURCES bus_codec_test.cpp bus_load_test.cpp dbc_test.cpp
  DEPS ildvs_bus
  LABELS unit)
target_compile_definitions(ildvs_bus_unit_tests PRIVATE ILDVS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
ildvs_test(ildvs_kinematics_tests SOURCES kinematics_test.cpp DEPS ildvs_kinematics LABELS unit)
ildvs_test(ildvs_bus_engine_tests SOURCES bus_engine_test.cpp DEPS ildvs_bus ildvs_robot_sim LABELS unit)
ildvs_test(ildvs_bus_alloc_tests SOURCES bus_alloc_test.cpp DEPS ildvs_bus ildvs_robot_sim LABELS unit)
