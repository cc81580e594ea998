#include "bus_section.hpp"

#include "bus/bus_config.hpp"
#include "config/yaml_print.hpp"

namespace ildvs::controld {

BusConfig read_bus_config(const config::Node& n, double cycle_rate_hz) {
  BusConfig c;
  c.backend = n.choice("backend", {"loopback", "socketcan", "udp"});
  if (c.backend != "loopback") {
    c.hardware = bus::parse_bus_config(n, cycle_rate_hz);
    return c;
  }
  const config::Node l = n.child("loopback");
  auto& robot = c.loopback;
  robot.initial.position = l.vector3("initial_position_m");
  robot.initial.orientation = l.unit_quaternion("initial_quaternion_wxyz");
  robot.time_constant_s = l.number_or("time_constant_s", robot.time_constant_s, 0.0, 1.0);
  robot.silent_after_s = l.number_or("silent_after_s", robot.silent_after_s, -1.0, 1e6);
  robot.fault_after_s = l.number_or("fault_after_s", robot.fault_after_s, -1.0, 1e6);
  return c;
}

void emit_bus_config(YAML::Emitter& out, const BusConfig& c) {
  out << YAML::Key << "bus" << YAML::Value << YAML::BeginMap;
  if (c.backend == "loopback") {
    out << YAML::Key << "backend" << YAML::Value << c.backend;
    const auto& l = c.loopback;
    out << YAML::Key << "loopback" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "initial_position_m" << YAML::Value << YAML::Flow
        << config::as_list(l.initial.position);
    out << YAML::Key << "initial_quaternion_wxyz" << YAML::Value << YAML::Flow
        << config::as_list(l.initial.orientation);
    out << YAML::Key << "time_constant_s" << YAML::Value << l.time_constant_s;
    out << YAML::Key << "silent_after_s" << YAML::Value << l.silent_after_s;
    out << YAML::Key << "fault_after_s" << YAML::Value << l.fault_after_s;
    out << YAML::EndMap;
  } else {
    bus::emit_bus_settings(out, c.hardware);
  }
  out << YAML::EndMap;
}

}  // namespace ildvs::controld
