// The one place that knows which robot-bus backends exist: the `bus:` section of the daemon's config and the
// factory that builds the selected backend. Backends are added here (SocketCAN and UDP from the bus issue)
// without touching the control loop, which only sees bus::RobotBus.
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>

#include "bus/loopback_robot.hpp"
#include "bus/robot_bus.hpp"
#include "config/yaml_config.hpp"

namespace ildvs::controld {

struct BusConfig {
  std::string backend = "loopback";  // loopback
  bus::LoopbackRobotConfig loopback;
};

// The `bus:` section. Throws config::ConfigError naming the key.
BusConfig read_bus_config(const config::Node& bus);
void emit_bus_config(YAML::Emitter& out, const BusConfig& config);

// Builds the configured backend; throws std::runtime_error when it cannot be opened.
std::unique_ptr<bus::RobotBus> make_robot_bus(const BusConfig& config);

}  // namespace ildvs::controld
