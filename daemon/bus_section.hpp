// The `bus:` section of the daemon's config: which robot-bus backend runs and its settings.
//   loopback:        an in-process robot following the commands with a first-order lag (tests, laptop demo);
//   socketcan, udp:  the pose or CiA 402 joint protocol over CAN_RAW or over UDP on loopback (shared/bus,
//                    docs/can.md), the section read by bus::parse_bus_config like ildvs-simrobot does.
// Part of the controld schema (ildvs_controld_config); the factory that builds the backend is bus_factory.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "bus/bus_settings.hpp"
#include "bus/loopback_robot.hpp"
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
// `bus: {...}` as read_bus_config reads it back.
void emit_bus_config(YAML::Emitter& out, const BusConfig& config);

}  // namespace ildvs::controld
