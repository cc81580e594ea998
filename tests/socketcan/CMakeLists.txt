# Real SocketCAN tests. This VM's kernel has no AF_CAN, so they run inside user-mode Linux (docs/design.md §4.2): one
# ctest test boots the guest once and runs socketcan_stage.sh there (the gtest binary below, the 1 kHz exchange
# of ildvs-controld and of ildvs bus-check with ildvs-simrobot, error frames from cansend).
ildvs_executable(ildvs_socketcan_tests SOURCES socketcan_test.cpp DEPS ildvs_bus_io ildvs_test_headers
  GTest::gtest_main)

add_test(NAME socketcan_uml_stage
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_uml.sh ${CMAKE_CURRENT_SOURCE_DIR}/socketcan_stage.sh
          ${CMAKE_CURRENT_BINARY_DIR}/uml-out)
# RUN_SERIAL: the 1 kHz exchange shares the guest's one CPU with nothing else from the suite.
set_tests_properties(socketcan_uml_stage PROPERTIES
  LABELS "socketcan;no_sanitizer" TIMEOUT 300 RUN_SERIAL TRUE
  ENVIRONMENT "ILDVS_BUILD=${PROJECT_BINARY_DIR};ILDVS_SOURCE=${PROJECT_SOURCE_DIR}")
