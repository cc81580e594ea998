# The controller of ildvs-controld as pure code: feature screening, state machine, the per-cycle step.
ildvs_library(ildvs_control SOURCES feature_screen.cpp feature_source.cpp controller.cpp DEPS ildvs_core ildvs_safety ildvs_robot_interface ildvs_node ildvs_clock)
