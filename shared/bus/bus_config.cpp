#include "bus/bus_config.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "core/so3.hpp"
#include "kinematics/franka_panda.hpp"

namespace ildvs::bus {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Pose parse_pose(const config::Node& n) {
  Pose p;
  const auto xyz = n.numbers("position", 3);
  p.position = {xyz[0], xyz[1], xyz[2]};
  if (n.has("rpy_deg")) {
    const auto rpy = n.numbers("rpy_deg", 3);
    p.orientation = Eigen::AngleAxisd(rpy[2] * kDeg, Eigen::Vector3d::UnitZ()) *
                    Eigen::AngleAxisd(rpy[1] * kDeg, Eigen::Vector3d::UnitY()) *
                    Eigen::AngleAxisd(rpy[0] * kDeg, Eigen::Vector3d::UnitX());
  }
  return p;
}

// A DH description: {name, convention, joints: [{a, d, alpha_deg, theta_offset_deg, min_deg, max_deg,
// max_velocity_deg_s}, ...], base: {position, rpy_deg}, tool: {position, rpy_deg}}.
kinematics::KinematicChain parse_kinematics(const config::Node& k) {
  kinematics::KinematicChain c;
  c.name = k.get_or<std::string>("name", "custom");
  c.convention = k.choice("convention", {"modified", "standard"}) == "standard"
                     ? kinematics::DhConvention::standard
                     : kinematics::DhConvention::modified;
  for (const auto& row : k.list("joints")) {
    kinematics::DhJoint d;
    d.a = row.get<double>("a");
    d.d = row.get<double>("d");
    d.alpha = row.get<double>("alpha_deg") * kDeg;
    d.theta_offset = row.get_or<double>("theta_offset_deg", 0.0) * kDeg;
    d.min = row.get<double>("min_deg") * kDeg;
    d.max = row.get<double>("max_deg") * kDeg;
    d.max_velocity = row.number("max_velocity_deg_s", 1e-3, 1e4) * kDeg;
    c.joints.push_back(d);
  }
  if (const auto base = k.optional_child("base")) c.base_T_link0 = parse_pose(*base);
  if (const auto tool = k.optional_child("tool")) c.flange_T_tool = parse_pose(*tool);
  const std::string problem = kinematics::validate(c);
  if (!problem.empty()) k.fail("joints", problem);
  return c;
}

void emit_pose(YAML::Emitter& out, const char* key, const Pose& p) {
  const Eigen::Vector3d ypr = p.orientation.toRotationMatrix().eulerAngles(2, 1, 0) / kDeg;
  out << YAML::Key << key << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "position" << YAML::Value << YAML::Flow
      << std::vector<double>{p.position.x(), p.position.y(), p.position.z()};
  out << YAML::Key << "rpy_deg" << YAML::Value << YAML::Flow << std::vector<double>{ypr(2), ypr(1), ypr(0)};
  out << YAML::EndMap;
}

void emit_kinematics(YAML::Emitter& out, const kinematics::KinematicChain& c) {
  out << YAML::Key << "kinematics" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << c.name;
  out << YAML::Key << "convention" << YAML::Value
      << (c.convention == kinematics::DhConvention::standard ? "standard" : "modified");
  out << YAML::Key << "joints" << YAML::Value << YAML::BeginSeq;
  for (const auto& j : c.joints) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "a" << YAML::Value << j.a << YAML::Key << "d"
        << YAML::Value << j.d << YAML::Key << "alpha_deg" << YAML::Value << j.alpha / kDeg << YAML::Key
        << "theta_offset_deg" << YAML::Value << j.theta_offset / kDeg << YAML::Key << "min_deg" << YAML::Value
        << j.min / kDeg << YAML::Key << "max_deg" << YAML::Value << j.max / kDeg << YAML::Key
        << "max_velocity_deg_s" << YAML::Value << j.max_velocity / kDeg << YAML::EndMap;
  }
  out << YAML::EndSeq;
  emit_pose(out, "base", c.base_T_link0);
  emit_pose(out, "tool", c.flange_T_tool);
  out << YAML::EndMap;
}

}  // namespace

void emit_bus_settings(YAML::Emitter& out, const BusSettings& s) {
  const auto key = [&out](const char* k) -> YAML::Emitter& { return out << YAML::Key << k << YAML::Value; };
  key("backend") << (s.transport.kind == TransportKind::udp ? "udp" : "socketcan");
  key("interface") << s.transport.interface;
  key("udp") << YAML::BeginMap;
  key("local_port") << s.transport.udp_local_port;
  key("peer_port") << s.transport.udp_peer_port;
  out << YAML::EndMap;
  key("receive_buffer_bytes") << s.transport.receive_buffer_bytes;
  key("protocol") << (s.protocol == Protocol::joint ? "joint" : "pose");
  key("can_fd") << s.can_fd;
  key("bitrate") << s.bitrates.nominal_bps;
  if (s.can_fd) key("data_bitrate") << s.bitrates.data_bps;
  key("max_load") << s.max_load;
  key("feedback_timeout_ms") << static_cast<double>(s.feedback_timeout_ns) / 1e6;
  key("heartbeat_period_ms") << s.heartbeat_period_s * 1e3;
  key("heartbeat_timeout_ms") << static_cast<double>(s.heartbeat_timeout_ns) / 1e6;
  key("pose") << YAML::BeginMap;
  key("robot_node") << static_cast<int>(s.pose.robot_node);
  out << YAML::EndMap;
  key("joint") << YAML::BeginMap;
  std::vector<int> ids(s.joint.node_ids.begin(), s.joint.node_ids.end());
  key("node_ids") << YAML::Flow << ids;
  key("counts_per_revolution") << s.joint.counts_per_rad * 2 * std::numbers::pi;
  key("max_tracking_error_m") << s.joint.max_tracking_error_m;
  key("max_tracking_error_deg") << s.joint.max_tracking_error_rad / kDeg;
  key("ik") << YAML::BeginMap;
  key("damping") << s.joint.ik.damping;
  key("iterations") << s.joint.ik.max_iterations;
  out << YAML::EndMap;
  if (s.joint.chain.name != kinematics::franka_panda().name) emit_kinematics(out, s.joint.chain);
  out << YAML::EndMap;
}

BusSettings default_bus_settings(double cycle_rate_hz) {
  BusSettings s;
  s.cycle_rate_hz = cycle_rate_hz;
  // Always complete (the Panda, nodes 1..n), so a tool can switch the protocol on its command line.
  s.joint.chain = kinematics::franka_panda();
  s.joint.node_ids.clear();
  for (int i = 0; i < s.joint.chain.dof(); ++i)
    s.joint.node_ids.push_back(static_cast<std::uint8_t>(i + 1));
  return s;
}

BusSettings parse_bus_config(const config::Node& b, double cycle_rate_hz) {
  BusSettings s = default_bus_settings(cycle_rate_hz);
  s.transport.kind =
      b.choice("backend", {"socketcan", "udp"}) == "udp" ? TransportKind::udp : TransportKind::socketcan;
  s.transport.interface = b.get_or<std::string>("interface", s.transport.interface);
  if (const auto udp = b.optional_child("udp")) {
    s.transport.udp_local_port =
        static_cast<std::uint16_t>(udp->integer_or("local_port", s.transport.udp_local_port, 1024, 65535));
    s.transport.udp_peer_port =
        static_cast<std::uint16_t>(udp->integer_or("peer_port", s.transport.udp_peer_port, 1024, 65535));
    if (s.transport.udp_local_port == s.transport.udp_peer_port)
      udp->fail("peer_port", "must differ from local_port");
  }
  s.transport.receive_buffer_bytes =
      b.integer_or("receive_buffer_bytes", s.transport.receive_buffer_bytes, 65536, 64 << 20);
  s.protocol = b.choice("protocol", {"pose", "joint"}) == "joint" ? Protocol::joint : Protocol::pose;
  s.can_fd = b.get_or<bool>("can_fd", s.can_fd);
  s.bitrates.nominal_bps = b.number_or("bitrate", s.bitrates.nominal_bps, 10e3, 1e6);
  if (s.can_fd) {
    s.bitrates.data_bps = b.number("data_bitrate", s.bitrates.nominal_bps, 12e6);
  } else if (b.has("data_bitrate")) {
    b.fail("data_bitrate", "only used with can_fd: true");
  }
  s.max_load = b.number_or("max_load", s.max_load, 0.05, 1.0);
  const auto ms = [](std::int64_t ns) { return static_cast<double>(ns) / 1e6; };
  s.feedback_timeout_ns = static_cast<std::int64_t>(
      b.number_or("feedback_timeout_ms", ms(s.feedback_timeout_ns), 1, 10000) * 1e6);
  s.heartbeat_period_s = b.number_or("heartbeat_period_ms", s.heartbeat_period_s * 1e3, 1, 10000) / 1e3;
  s.heartbeat_timeout_ns = static_cast<std::int64_t>(
      b.number_or("heartbeat_timeout_ms", ms(s.heartbeat_timeout_ns), 1, 60000) * 1e6);
  if (s.heartbeat_timeout_ns <= static_cast<std::int64_t>(s.heartbeat_period_s * 1e9)) {
    b.fail("heartbeat_timeout_ms", "must exceed heartbeat_period_ms (CiA 301 recommends about 3 periods)");
  }
  if (static_cast<double>(s.feedback_timeout_ns) * cycle_rate_hz < 2e9) {
    b.fail("feedback_timeout_ms", "must span at least 2 control cycles");
  }

  if (const auto p = b.optional_child("pose")) {
    s.pose.robot_node = static_cast<std::uint8_t>(p->integer_or("robot_node", s.pose.robot_node, 1, 127));
  }
  const auto j = b.optional_child("joint");
  {
    if (j && j->has("kinematics")) s.joint.chain = parse_kinematics(j->child("kinematics"));
    s.joint.node_ids.clear();
    if (j && j->has("node_ids")) {
      const auto ids = j->numbers("node_ids", static_cast<std::size_t>(s.joint.chain.dof()));
      for (const double id : ids) {
        if (id < 1 || id > 127 || id != std::floor(id))
          j->fail("node_ids", "node ids are integers in 1..127");
        s.joint.node_ids.push_back(static_cast<std::uint8_t>(id));
      }
    } else {
      for (int i = 0; i < s.joint.chain.dof(); ++i)
        s.joint.node_ids.push_back(static_cast<std::uint8_t>(i + 1));
    }
    if (j) {
      if (j->has("counts_per_revolution"))
        s.joint.counts_per_rad = j->number("counts_per_revolution", 16, 1 << 30) / (2 * std::numbers::pi);
      s.joint.max_tracking_error_m =
          j->number_or("max_tracking_error_m", s.joint.max_tracking_error_m, 1e-5, 1.0);
      s.joint.max_tracking_error_rad =
          j->number_or("max_tracking_error_deg", s.joint.max_tracking_error_rad / kDeg, 1e-3, 90) * kDeg;
      if (const auto ik = j->optional_child("ik")) {
        s.joint.ik.damping = ik->number_or("damping", s.joint.ik.damping, 1e-6, 1.0);
        s.joint.ik.max_iterations = ik->integer_or("iterations", s.joint.ik.max_iterations, 1, 100);
      }
    }
  }
  const std::string problem = check_settings(s);
  if (!problem.empty()) b.fail("", problem);
  return s;
}

std::string describe_settings(const BusSettings& s) {
  std::ostringstream o;
  o << "bus: " << describe_configuration(s) << "\n";
  o << "  backend: " << (s.transport.kind == TransportKind::udp ? "udp" : "socketcan");
  if (s.transport.kind == TransportKind::udp) {
    o << " (127.0.0.1:" << s.transport.udp_local_port << " -> :" << s.transport.udp_peer_port << ")\n";
  } else {
    o << " (" << s.transport.interface << ")\n";
  }
  const BusLoad load = bus_load(s);
  o << "  bus load: " << describe_bus_load(load, "cycle") << "\n";
  o << "  feedback timeout " << static_cast<double>(s.feedback_timeout_ns) / 1e6 << " ms, heartbeat "
    << s.heartbeat_period_s * 1e3 << " ms (timeout " << static_cast<double>(s.heartbeat_timeout_ns) / 1e6
    << " ms)\n";
  if (s.protocol == Protocol::joint) {
    o << "  kinematics: " << s.joint.chain.name << ", " << s.joint.chain.dof() << " joints, node ids";
    for (const auto n : s.joint.node_ids)
      o << " " << static_cast<int>(n);
    o << ", " << s.joint.counts_per_rad * 2 * std::numbers::pi << " counts/rev\n";
  } else {
    o << "  robot node " << static_cast<int>(s.pose.robot_node) << "\n";
  }
  return o.str();
}

}  // namespace ildvs::bus
