# NODE inference: model file, state map and integrator; the allocation test has its own binary (it interposes malloc).
ildvs_test(test_node SOURCES test_node_model.cpp test_node_integrator.cpp DEPS ildvs_node LABELS unit)
ildvs_test(test_node_alloc SOURCES test_node_alloc.cpp alloc_counter.cpp DEPS ildvs_node LABELS unit)
