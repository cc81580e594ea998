find_package(Threads REQUIRED)
# NODE training (issue 3): demonstration loading and preprocessing, the segment loss with its exact gradient, Adam,
# the multi-threaded trainer and rollout evaluation; the state envelope of the data, perturbed starts and robustness
# rollouts (issue 11). Tools link this; the daemon links only ildvs_node.
ildvs_library(ildvs_node_train
  SOURCES demo_csv.cpp preprocess.cpp segment_loss.cpp adam.cpp fork_join.cpp trainer.cpp evaluation.cpp
          demo_envelope.cpp perturbed_starts.cpp robustness.cpp
  DEPS ildvs_node Threads::Threads)
