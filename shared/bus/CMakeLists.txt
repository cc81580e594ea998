# The robot-bus interface and the in-process loopback robot backend.
ildvs_library(ildvs_bus SOURCES loopback_robot.cpp DEPS ildvs_core)
