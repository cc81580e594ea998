#include "bus_factory.hpp"

#include <sstream>
#include <stdexcept>

#include "bus/bus_config.hpp"
#include "bus/fault_names.hpp"
#include "bus/make_robot_bus.hpp"

namespace ildvs::controld {
namespace {

Eigen::Vector3d vector3(const config::Node& n, std::string_view key) {
  const auto v = n.numbers(key, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Quaterniond unit_quaternion(const config::Node& n, std::string_view key) {
  const auto v = n.numbers(key, 4);
  const Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
  if (std::abs(q.norm() - 1.0) > 1e-6) n.fail(key, "quaternion (w, x, y, z) must have unit norm");
  return q.normalized();
}

}  // namespace

BusConfig read_bus_config(const config::Node& n, double cycle_rate_hz) {
  BusConfig c;
  c.backend = n.choice("backend", {"loopback", "socketcan", "udp"});
  if (c.backend != "loopback") {
    c.hardware = bus::parse_bus_config(n, cycle_rate_hz);
    return c;
  }
  const config::Node l = n.child("loopback");
  c.loopback.initial.position = vector3(l, "initial_position_m");
  c.loopback.initial.orientation = unit_quaternion(l, "initial_quaternion_wxyz");
  c.loopback.time_constant_s = l.number_or("time_constant_s", c.loopback.time_constant_s, 0.0, 1.0);
  c.loopback.silent_after_s = l.number_or("silent_after_s", -1.0, -1.0, 1e6);
  c.loopback.fault_after_s = l.number_or("fault_after_s", -1.0, -1.0, 1e6);
  return c;
}

void emit_bus_config(YAML::Emitter& out, const BusConfig& c) {
  out << YAML::Key << "bus" << YAML::Value << YAML::BeginMap;
  if (c.backend == "loopback") {
    out << YAML::Key << "backend" << YAML::Value << c.backend;
    const auto& l = c.loopback;
    out << YAML::Key << "loopback" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "initial_position_m" << YAML::Value << YAML::Flow
        << std::vector<double>{l.initial.position.x(), l.initial.position.y(), l.initial.position.z()};
    out << YAML::Key << "initial_quaternion_wxyz" << YAML::Value << YAML::Flow
        << std::vector<double>{l.initial.orientation.w(), l.initial.orientation.x(),
                               l.initial.orientation.y(), l.initial.orientation.z()};
    out << YAML::Key << "time_constant_s" << YAML::Value << l.time_constant_s;
    out << YAML::Key << "silent_after_s" << YAML::Value << l.silent_after_s;
    out << YAML::Key << "fault_after_s" << YAML::Value << l.fault_after_s;
    out << YAML::EndMap;
  } else {
    bus::emit_bus_settings(out, c.hardware);
  }
  out << YAML::EndMap;
}

std::unique_ptr<bus::RobotBus> make_robot_bus(const BusConfig& c) {
  if (c.backend == "loopback") return std::make_unique<bus::LoopbackRobot>(c.loopback);
  return bus::make_robot_bus(c.hardware);
}

std::string describe_health(const bus::BusHealth& h) {
  std::ostringstream o;
  o << h.frames_sent << " frames sent, " << h.frames_received << " received, " << h.errors << " errors, "
    << (h.faults == bus::bus_fault_none ? "no faults" : "faults " + bus::fault_names(h.faults));
  if (h.foreign_dropped > 0) o << ", " << h.foreign_dropped << " foreign datagrams dropped";
  return o.str();
}

}  // namespace ildvs::controld
