# Serial-arm kinematics from a DH description: forward kinematics, geometric Jacobian, damped-least-squares IK.
ildvs_library(ildvs_kinematics SOURCES dh_chain.cpp ik.cpp franka_panda.cpp DEPS ildvs_core)
