# Simulators around the core (no I/O): the point-feature closed loop.
ildvs_library(ildvs_sim SOURCES point_servo.cpp box_camera.cpp DEPS ildvs_core)
