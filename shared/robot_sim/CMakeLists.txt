# The robot side of both bus protocols, for ildvs-simrobot and in-process tests: frames in, frames out, no I/O.
ildvs_library(ildvs_robot_sim SOURCES sim_robot.cpp pose_robot.cpp joint_robot.cpp DEPS ildvs_bus ildvs_kinematics)
