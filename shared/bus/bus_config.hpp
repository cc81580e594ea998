// The `bus:` section of a process's YAML config (the daemon includes it in its one schema; ildvs-simrobot and
// `ildvs bus-check` read the same section). Every key is documented in docs/can.md and config/bus.yaml.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "bus/bus_settings.hpp"
#include "config/yaml_config.hpp"

namespace ildvs::bus {

// What the section means with none of its optional keys: the struct's defaults, the Franka Panda's chain with
// drive nodes 1..n, the caller's cycle rate. parse_bus_config starts from it; a tool writing a config does
// too.
BusSettings default_bus_settings(double cycle_rate_hz);

// Reads and validates the section (`bus` is the node of the section itself). cycle_rate_hz is the control
// loop's rate from the caller's own schema. Throws config::ConfigError naming the file, line and key,
// including the bus-load refusal with its numbers.
BusSettings parse_bus_config(const config::Node& bus, double cycle_rate_hz);

// The settings as the keys of a `bus:` map (the caller opened the map): what parse_bus_config reads back to
// the same settings. The kinematics are written only for a custom arm (absent means the Franka Panda).
void emit_bus_settings(YAML::Emitter& out, const BusSettings& settings);

// The effective settings, one key per line, for a process to print at start-up (no default is silent).
std::string describe_settings(const BusSettings& settings);

}  // namespace ildvs::bus
