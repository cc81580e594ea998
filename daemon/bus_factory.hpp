// The one place that knows which robot-bus backends the daemon has: the `bus:` section of its config and the
// factory that builds the selected backend. The control loop only sees bus::RobotBus.
//   loopback:        an in-process robot following the commands with a first-order lag (tests, laptop demo);
//   socketcan, udp:  the pose or CiA 402 joint protocol over CAN_RAW or over UDP on loopback (shared/bus,
//                    docs/can.md), the section read by bus::parse_bus_config like ildvs-simrobot does.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>

#include "bus/bus_settings.hpp"
#include "bus/loopback_robot.hpp"
#include "bus/robot_bus.hpp"
#include "config/yaml_config.hpp"

namespace ildvs::controld {

struct BusConfig {
  std::string backend = "loopback";   // loopback | socketcan | udp
  bus::LoopbackRobotConfig loopback;  // backend loopback
  bus::BusSettings hardware;          // backends socketcan and udp
};

// The `bus:` section; cycle_rate_hz is the loop's rate (the bus-load check needs it). Throws
// config::ConfigError naming the key (including the bus-load refusal with its numbers).
BusConfig read_bus_config(const config::Node& bus, double cycle_rate_hz);
void emit_bus_config(YAML::Emitter& out, const BusConfig& config);

// Builds the configured backend; throws std::runtime_error when it cannot be opened.
std::unique_ptr<bus::RobotBus> make_robot_bus(const BusConfig& config);

// "412031 frames sent, 824062 received, 0 errors, no faults": the bus's counters, for the exit log line.
std::string describe_health(const bus::BusHealth& health);

}  // namespace ildvs::controld
