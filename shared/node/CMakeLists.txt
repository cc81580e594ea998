# NODE inference (DESIGN §3.5): the network, the state map, the model file codec and the run-time integrator. Eigen
# and the core only, so the control daemon links this without the trainer.
ildvs_library(ildvs_node
  SOURCES mlp.cpp state_map.cpp model.cpp node_integrator.cpp
  DEPS ildvs_core)
