// The one place that builds the robot-bus backend the `bus:` section (bus_section.hpp) selects. The control
// loop only sees bus::RobotBus.
#pragma once

#include <memory>
#include <string>

#include "bus/robot_bus.hpp"
#include "bus_section.hpp"

namespace ildvs::controld {

// Opens the backend `config` selects: the in-process loopback robot, or a hardware transport through
// bus::make_robot_bus (shared/bus, from the hardware BusSettings). Throws std::runtime_error when it cannot
// be opened.
std::unique_ptr<bus::RobotBus> open_controld_bus(const BusConfig& config);

// "412031 frames sent, 824062 received, 0 errors, no faults": the bus's counters, for the exit log line.
std::string describe_health(const bus::BusHealth& health);

}  // namespace ildvs::controld
