# The `ildvs` operator tool: one executable, one subcommand per file under ildvs/ (`topic` is a family of
# topic_<verb>.cpp files behind cmd_topic.cpp).
ildvs_executable(ildvs
  SOURCES ildvs/main.cpp ildvs/subcommands.cpp ildvs/cmd_sim.cpp
          ildvs/cmd_topic.cpp ildvs/topic_common.cpp ildvs/topic_list.cpp ildvs/topic_echo.cpp ildvs/topic_hz.cpp
          ildvs/topic_record.cpp ildvs/topic_pub.cpp
          ildvs/cmd_train.cpp ildvs/cmd_rollout.cpp ildvs/node_cli.cpp ildvs/node_plots.cpp
  DEPS ildvs_sim ildvs_cli ildvs_plot ildvs_dds ildvs_command ildvs_node_train)

# One-way features latency between two processes, for tools/bench-dds-latency.
ildvs_executable(ildvs-dds-latency SOURCES bench/dds_latency.cpp DEPS ildvs_dds ildvs_cli)
