# Unit tests of the functional core: no processes, no I/O.
ildvs_test(test_core
  SOURCES test_vs_law.cpp test_interaction.cpp test_so3.cpp test_frames.cpp test_box_features.cpp test_schemes.cpp
  DEPS ildvs_core LABELS unit)
ildvs_test(test_sim SOURCES test_closed_loop.cpp DEPS ildvs_sim LABELS unit)
# NODE inference: model file, state map and integrator; the allocation test has its own binary (it interposes malloc).
ildvs_test(test_node SOURCES test_node_model.cpp test_node_integrator.cpp DEPS ildvs_node LABELS unit)
ildvs_test(test_node_alloc SOURCES test_node_alloc.cpp alloc_counter.cpp DEPS ildvs_node LABELS unit)
# NODE training: kernels, exact gradient, Adam, worker pool, reproducibility; demonstration loading.
ildvs_test(test_node_train SOURCES test_node_dense.cpp test_node_train.cpp test_node_demos.cpp DEPS ildvs_node_train LABELS unit)
target_compile_definitions(test_node_train PRIVATE ILDVS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# NODE training on the shipped demonstrations, reduced schedule (a few seconds each on 2 cores).
ildvs_test(test_node_training SOURCES test_node_training.cpp DEPS ildvs_node_train LABELS unit)
target_compile_definitions(test_node_training PRIVATE ILDVS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
