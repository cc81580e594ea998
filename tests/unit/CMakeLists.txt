# Unit tests of the functional core: no processes, no I/O.
ildvs_test(test_core
  SOURCES test_vs_law.cpp test_interaction.cpp test_so3.cpp test_frames.cpp test_box_features.cpp test_schemes.cpp
  DEPS ildvs_core LABELS unit)
ildvs_test(test_sim SOURCES test_closed_loop.cpp DEPS ildvs_sim LABELS unit)
ildvs_test(test_ipc SOURCES test_triple_buffer.cpp test_spsc_ring.cpp DEPS ildvs_ipc Threads::Threads LABELS unit)
ildvs_test(test_safety SOURCES test_safety_gate.cpp DEPS ildvs_safety LABELS unit)
ildvs_test(test_control SOURCES test_feature_screen.cpp test_controller.cpp DEPS ildvs_control ildvs_sim LABELS unit)
