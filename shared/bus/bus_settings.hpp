// Everything a robot-bus backend needs to know, as plain values (bus/bus_config.hpp reads them from YAML),
// and the start-up bus-load check over the frames one cycle of the chosen protocol puts on the bus.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bus/bus_load.hpp"
#include "kinematics/dh_chain.hpp"
#include "kinematics/ik.hpp"

namespace ildvs::bus {

enum class TransportKind : std::uint8_t { socketcan, udp };
enum class Protocol : std::uint8_t { pose, joint };

struct TransportSettings {
  TransportKind kind = TransportKind::socketcan;
  std::string interface = "vcan0";  // socketcan
  // Above Linux's ephemeral range (32768-60999), so no socket bound to port 0 on the robot PC (DDS binds
  // many) can hold one when the daemon starts.
  std::uint16_t udp_local_port = 61100;  // udp: the controller's port on 127.0.0.1
  std::uint16_t udp_peer_port = 61101;   // udp: the robot's port on 127.0.0.1
  int receive_buffer_bytes = 1 << 20;    // socket receive buffer: room for ~1000 frames of scheduling delay
};

struct PoseSettings {
  std::uint8_t robot_node = 16;  // the robot's CANopen node id: heartbeat 0x700 + node (0x710)
};

struct JointSettings {
  std::vector<std::uint8_t> node_ids;  // one CiA 402 drive per joint, in joint order
  double counts_per_rad = 524288.0 / (2.0 * 3.14159265358979323846);  // 2^19 counts per revolution
  kinematics::KinematicChain chain;
  kinematics::IkParams ik{0.02, 8, 1e-6, 1e-6, 0.2};  // per cycle: a few iterations from the previous target
  double max_tracking_error_m = 0.005;  // larger IK residual after limits: the target is unreachable
  double max_tracking_error_rad = 0.05;
};

struct BusSettings {
  TransportSettings transport;
  Protocol protocol = Protocol::pose;
  bool can_fd = false;
  Bitrates bitrates;
  double max_load = 0.9;            // share of each cycle the cyclic frames may occupy
  double cycle_rate_hz = 1000.0;    // the control loop's rate (from the daemon's own config)
  double heartbeat_period_s = 0.1;  // the robot's heartbeat producer time (for the load check)
  std::int64_t feedback_timeout_ns = 20'000'000;
  std::int64_t heartbeat_timeout_ns = 300'000'000;
  PoseSettings pose;
  JointSettings joint;
};

// Which end of the bus a transport serves: the controller receives feedback, the (simulated) robot receives
// commands. Receive filters and the UDP port pair follow from it.
enum class Role : std::uint8_t { controller, robot };

// An acceptance filter: a frame is received when (frame.id & mask) == (id & mask). 11-bit data frames only.
struct IdFilter {
  std::uint32_t id = 0;
  std::uint32_t mask = 0x7FF;
};

// The frames `role` needs from the bus (error frames are subscribed separately).
std::vector<IdFilter> receive_filters(const BusSettings& settings, Role role);
bool accepted(std::span<const IdFilter> filters, std::uint32_t id);

// The frames one cycle puts on the bus (commands, SYNC, feedback, and heartbeats pro rata).
std::vector<FrameShape> cycle_frames(const BusSettings& settings);
BusLoad bus_load(const BusSettings& settings);
// "pose mode, classic CAN at 1 Mbit/s, 1000 Hz"
std::string describe_configuration(const BusSettings& settings);
// Empty when the settings are consistent and the cycle fits the bus; else the reason, with the numbers.
std::string check_settings(const BusSettings& settings);

}  // namespace ildvs::bus
