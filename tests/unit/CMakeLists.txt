# Unit tests: no processes, no network; each file tests one library.
ildvs_test(test_ipc SOURCES test_triple_buffer.cpp test_spsc_ring.cpp DEPS ildvs_ipc Threads::Threads LABELS unit)
ildvs_test(test_safety SOURCES test_safety_gate.cpp DEPS ildvs_safety LABELS unit)
