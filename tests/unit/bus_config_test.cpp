// The `bus:` YAML section: the shipped example parses, bad values name file, line and key, and a bus that
// cannot carry the configuration is refused with the numbers.
#include "bus/bus_config.hpp"

#include <gtest/gtest.h>

#include "error_message.hpp"
#include "kinematics/franka_panda.hpp"

namespace ildvs::bus {
namespace {

BusSettings parse(const std::string& yaml, double rate = 1000.0) {
  const auto root = config::Node::parse(yaml, "test.yaml");
  const BusSettings s = parse_bus_config(root.child("bus"), rate);
  root.reject_unknown_keys();
  return s;
}

std::string error_of(const std::string& yaml, double rate = 1000.0) {
  return test::error_message<config::ConfigError>([&] { parse(yaml, rate); }, "no error");
}

TEST(BusConfig, ShippedExampleParses) {
  const auto root = config::Node::load_file(ILDVS_SOURCE_DIR "/config/bus.yaml");
  const BusSettings s = parse_bus_config(root.child("bus"), 1000.0);
  root.reject_unknown_keys();
  EXPECT_EQ(s.transport.kind, TransportKind::socketcan);
  EXPECT_EQ(s.transport.interface, "vcan0");
  EXPECT_EQ(s.protocol, Protocol::pose);
  EXPECT_EQ(s.pose.robot_node, 16);
  EXPECT_EQ(s.feedback_timeout_ns, 20'000'000);
  EXPECT_EQ(s.joint.node_ids.size(), 7u);
  EXPECT_NE(describe_settings(s).find("pose mode, classic CAN at 1 Mbit/s, 1000 Hz"), std::string::npos);
}

TEST(BusConfig, SevenJointsOnClassicCanAt1kHzIsRefusedWithFileLineAndNumbers) {
  const std::string e = error_of("bus:\n  backend: udp\n  protocol: joint\n");
  EXPECT_EQ(
      e.rfind("test.yaml:2: bus: the bus cannot carry this configuration: joint mode, 7 drives, classic CAN",
              0),
      0u)
      << e;
  EXPECT_NE(e.find("take 1.680 ms of a 1.000 ms cycle (168.0 % load, limit 90 %)"), std::string::npos) << e;
  // The same arm on CAN FD fits, and so does classic CAN at 500 Hz.
  EXPECT_NO_THROW(
      parse("bus:\n  backend: udp\n  protocol: joint\n  can_fd: true\n  data_bitrate: 5000000\n"));
  EXPECT_NO_THROW(parse("bus:\n  backend: udp\n  protocol: joint\n", 500.0));
}

TEST(BusConfig, BadValuesNameTheKey) {
  EXPECT_EQ(error_of("bus:\n  backend: can0\n"),
            "test.yaml:2: bus.backend: 'can0' is not one of socketcan, udp");
  EXPECT_EQ(error_of("bus:\n  backend: udp\n"), "test.yaml:2: bus.protocol: missing required key");
  const std::string head = "bus:\n  backend: udp\n  protocol: pose\n";
  EXPECT_EQ(error_of(head + "  data_bitrate: 5000000\n"),
            "test.yaml:4: bus.data_bitrate: only used with can_fd: true");
  EXPECT_EQ(error_of(head + "  udp: {local_port: 5000, peer_port: 5000}\n"),
            "test.yaml:4: bus.udp.peer_port: must differ from local_port");
  EXPECT_EQ(
      error_of(head + "  heartbeat_timeout_ms: 50\n"),
      "test.yaml:4: bus.heartbeat_timeout_ms: must exceed heartbeat_period_ms (CiA 301 recommends about 3 "
      "periods)");
  EXPECT_EQ(error_of(head + "  bitrat: 500000\n"), "test.yaml:4: bus.bitrat: unknown key");
  // Integer keys refuse a fraction instead of truncating it (a port 5000.5 is not port 5000).
  for (const std::string& key : {std::string("udp: {local_port: 5000.5, peer_port: 5001}"),
                                 std::string("udp: {local_port: 5000, peer_port: 5001.5}"),
                                 std::string("receive_buffer_bytes: 70000.5")}) {
    const std::string e = error_of(head + "  " + key + "\n");
    EXPECT_EQ(e.rfind("test.yaml:4: bus.", 0), 0u) << key << ": " << e;
    EXPECT_NE(e.find("integer"), std::string::npos) << key << ": " << e;
  }
  EXPECT_EQ(error_of("bus:\n  backend: udp\n  protocol: joint\n  can_fd: true\n  data_bitrate: 5000000\n"
                     "  joint:\n    node_ids: [1, 2, 3]\n"),
            "test.yaml:7: bus.joint.node_ids: expected a list of 7 numbers");
}

TEST(BusConfig, CustomKinematicsInDegreesMatchTheBuiltInPanda) {
  const std::string yaml = R"(bus:
  backend: udp
  protocol: joint
  can_fd: true
  data_bitrate: 5000000
  joint:
    kinematics:
      name: panda_from_yaml
      convention: modified
      joints:
        - {a: 0.0,     d: 0.333, alpha_deg: 0,   min_deg: -166.0031, max_deg: 166.0031, max_velocity_deg_s: 124.6180}
        - {a: 0.0,     d: 0.0,   alpha_deg: -90, min_deg: -101.0010, max_deg: 101.0010, max_velocity_deg_s: 124.6180}
        - {a: 0.0,     d: 0.316, alpha_deg: 90,  min_deg: -166.0031, max_deg: 166.0031, max_velocity_deg_s: 124.6180}
        - {a: 0.0825,  d: 0.0,   alpha_deg: 90,  min_deg: -176.0012, max_deg: -3.9992,  max_velocity_deg_s: 124.6180}
        - {a: -0.0825, d: 0.384, alpha_deg: -90, min_deg: -166.0031, max_deg: 166.0031, max_velocity_deg_s: 149.5416}
        - {a: 0.0,     d: 0.0,   alpha_deg: 90,  min_deg: -1.0027,   max_deg: 215.0024, max_velocity_deg_s: 149.5416}
        - {a: 0.088,   d: 0.0,   alpha_deg: 90,  min_deg: -166.0031, max_deg: 166.0031, max_velocity_deg_s: 149.5416}
      tool: {position: [0, 0, 0.107]}
)";
  const BusSettings s = parse(yaml);
  EXPECT_EQ(s.joint.chain.name, "panda_from_yaml");
  const kinematics::KinematicChain panda = kinematics::franka_panda();
  ASSERT_EQ(s.joint.chain.dof(), 7);
  for (int i = 0; i < 7; ++i) {
    EXPECT_NEAR(s.joint.chain.joints[i].alpha, panda.joints[i].alpha, 1e-12);
    EXPECT_NEAR(s.joint.chain.joints[i].min, panda.joints[i].min, 1e-5);
    EXPECT_NEAR(s.joint.chain.joints[i].max_velocity, panda.joints[i].max_velocity, 1e-5);
  }
  const auto q = kinematics::franka_panda_ready();
  EXPECT_LT((kinematics::forward_kinematics(s.joint.chain, q).position -
             kinematics::forward_kinematics(panda, q).position)
                .norm(),
            1e-12);
  std::string bad = yaml;
  bad.replace(bad.find("max_deg: -3.9992"), 16, "max_deg: -180.00");
  const std::string e = error_of(bad);
  EXPECT_NE(e.find("test.yaml:11: bus.joint.kinematics.joints: joint 4: min"), std::string::npos) << e;
}

}  // namespace
}  // namespace ildvs::bus
