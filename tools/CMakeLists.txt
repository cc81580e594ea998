# The `ildvs` operator tool: one executable, one subcommand per file under ildvs/.
ildvs_executable(ildvs
  SOURCES ildvs/main.cpp ildvs/subcommands.cpp ildvs/cmd_sim.cpp
  DEPS ildvs_sim ildvs_cli ildvs_plot)
