# What a controller knows of a robot and nothing of a protocol: the RobotBus interface with its command,
# feedback and health types (robot_bus.hpp) and the fault bits' names. Pure; ildvs_control links only this.
ildvs_library(ildvs_robot_interface SOURCES fault_names.cpp DEPS ildvs_core)

# The robot bus. ildvs_bus: the in-process loopback robot backend, frame codecs of both protocols (pose mode,
# CiA 402 joint mode), E2E checksum and counter, error-frame meaning, bus-load arithmetic, the DBC reader, and
# the two protocol engines over the FrameTransport interface. No sockets here: those are in ildvs_bus_io.
ildvs_library(ildvs_bus
  SOURCES loopback_robot.cpp bit_packing.cpp can_frame.cpp e2e.cpp pose_protocol.cpp canopen.cpp emcy.cpp
          error_frames.cpp bus_load.cpp bus_settings.cpp dbc.cpp frame_link.cpp pose_bus.cpp joint_bus.cpp
  DEPS ildvs_robot_interface ildvs_core ildvs_kinematics ildvs_clock ildvs_fileio)

# The edge: SocketCAN and UDP transports, the `bus:` config section, and make_robot_bus() for the daemon.
ildvs_library(ildvs_bus_io
  SOURCES socket_receive.cpp socket_transport.cpp socketcan_transport.cpp udp_transport.cpp free_udp_ports.cpp bus_config.cpp make_robot_bus.cpp
  DEPS ildvs_bus ildvs_config)
