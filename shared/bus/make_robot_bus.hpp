// The one entry point the daemon (and tools) use to get a robot bus from its settings: the transport the
// settings name (SocketCAN or UDP), the protocol engine (pose or CiA 402 joint mode) on top, owned together.
#pragma once

#include <memory>

#include "bus/bus_settings.hpp"
#include "bus/frame_transport.hpp"
#include "bus/robot_bus.hpp"

namespace ildvs::bus {

// Throws std::invalid_argument when check_settings() refuses the settings (bus load, node ids, kinematics)
// and std::runtime_error when the transport cannot be opened (no such interface, port in use, no AF_CAN).
std::unique_ptr<RobotBus> make_robot_bus(const BusSettings& settings);

// The transport alone, for the robot side (ildvs-simrobot) or tools: receive filters and UDP ports for
// `role`.
std::unique_ptr<FrameTransport> make_frame_transport(const BusSettings& settings, Role role);

}  // namespace ildvs::bus
