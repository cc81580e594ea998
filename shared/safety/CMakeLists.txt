# The safety gate: velocity scaling, jerk/acceleration limiting, workspace box (pure, no I/O).
ildvs_library(ildvs_safety SOURCES safety_gate.cpp DEPS ildvs_core)
