# Unit tests of the functional core: no processes, no I/O.
ildvs_test(test_core
  SOURCES test_vs_law.cpp test_interaction.cpp test_so3.cpp test_frames.cpp test_box_features.cpp test_schemes.cpp
  DEPS ildvs_core LABELS unit)
ildvs_test(test_sim SOURCES test_closed_loop.cpp DEPS ildvs_sim LABELS unit)
# NODE inference: model file, state map and integrator; the allocation test has its own binary (it interposes malloc).
ildvs_test(test_node SOURCES test_node_model.cpp test_node_integrator.cpp DEPS ildvs_node LABELS unit)
ildvs_test(test_node_alloc SOURCES test_node_alloc.cpp alloc_counter.cpp DEPS ildvs_node LABELS unit)
