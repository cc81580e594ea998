# The closed-loop demo's pure parts: the task from a demonstration, the run summary from status samples.
ildvs_library(ildvs_demo SOURCES run_summary.cpp demo_task.cpp DEPS ildvs_core ildvs_control ildvs_node_train ildvs_sim ildvs_sim_scene)
