# Unit tests of the functional core: no processes, no I/O.
ildvs_test(test_core
  SOURCES test_vs_law.cpp test_interaction.cpp test_so3.cpp test_frames.cpp test_box_features.cpp test_schemes.cpp
  DEPS ildvs_core LABELS unit)
ildvs_test(test_sim SOURCES test_closed_loop.cpp DEPS ildvs_sim LABELS unit)
add_subdirectory(vision)
