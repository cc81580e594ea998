# Real processes talking over the user-space UDP bus transport (the SocketCAN equivalent is tests/socketcan).
add_test(NAME bus_udp_exchange_and_faults
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bus_udp_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(bus_udp_exchange_and_faults PROPERTIES LABELS integration TIMEOUT 180)
