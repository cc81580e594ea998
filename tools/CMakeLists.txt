# The `ildvs` operator tool: one executable, one subcommand per file under ildvs/.
ildvs_executable(ildvs
  SOURCES ildvs/main.cpp ildvs/subcommands.cpp ildvs/cmd_sim.cpp ildvs/cmd_train.cpp ildvs/cmd_rollout.cpp
          ildvs/node_cli.cpp ildvs/node_plots.cpp
  DEPS ildvs_sim ildvs_cli ildvs_plot ildvs_node_train)
