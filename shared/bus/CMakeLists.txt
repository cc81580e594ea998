# The robot-bus interface (header only here; backends add their sources).
ildvs_library(ildvs_bus DEPS ildvs_core)
