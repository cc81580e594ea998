#include "bus/bus_settings.hpp"

#include <cstdio>

#include "bus/canopen.hpp"
#include "bus/pose_protocol.hpp"

namespace ildvs::bus {

std::vector<IdFilter> receive_filters(const BusSettings& s, Role role) {
  std::vector<IdFilter> f;
  if (s.protocol == Protocol::pose) {
    if (role == Role::controller) {
      f.push_back({pose::kMeasuredPositionId, 0x7FC});  // 0x110..0x113: measured pose and status
      f.push_back({canopen::kHeartbeatBase + s.pose.robot_node, 0x7FF});
    } else {
      f.push_back({pose::kTargetPositionId, 0x7FC});  // 0x100..0x103: targets
      f.push_back({canopen::kSyncId, 0x7FF});
    }
    return f;
  }
  if (role == Role::robot) {
    f.push_back({canopen::kNmtId, 0x7FF});
    f.push_back({canopen::kSyncId, 0x7FF});
  }
  for (const std::uint8_t n : s.joint.node_ids) {
    if (role == Role::controller) {
      f.push_back({canopen::kTpdo1Base + n, 0x7FF});
      f.push_back({canopen::kHeartbeatBase + n, 0x7FF});
      f.push_back({canopen::kEmcyBase + n, 0x7FF});
    } else {
      f.push_back({canopen::kRpdo1Base + n, 0x7FF});
    }
  }
  return f;
}

bool accepted(std::span<const IdFilter> filters, std::uint32_t id) {
  for (const auto& f : filters) {
    if ((id & f.mask) == (f.id & f.mask)) return true;
  }
  return false;
}

std::vector<FrameShape> cycle_frames(const BusSettings& s) {
  const double heartbeats_per_cycle = 1.0 / (s.heartbeat_period_s * s.cycle_rate_hz);
  const bool fd = s.can_fd;
  std::vector<FrameShape> f;
  f.push_back({1, false, false, false, 1.0});  // SYNC with counter
  if (s.protocol == Protocol::pose) {
    if (fd) {
      f.push_back({pose::kFdLength, true, true, false, 1.0});  // target
      f.push_back({pose::kFdLength, true, true, false, 1.0});  // measured
    } else {
      f.push_back({8, false, false, false, 2.0});  // target position, orientation
      f.push_back({8, false, false, false, 2.0});  // measured position, orientation
    }
    f.push_back({8, false, false, false, 1.0});  // status
    f.push_back({1, false, false, false, heartbeats_per_cycle});
  } else {
    const auto n = static_cast<double>(s.joint.node_ids.size());
    f.push_back({6, fd, fd, false, n});  // RPDO1 per drive
    f.push_back({6, fd, fd, false, n});  // TPDO1 per drive
    f.push_back({1, false, false, false, n * heartbeats_per_cycle});
  }
  return f;
}

BusLoad bus_load(const BusSettings& s) {
  const auto frames = cycle_frames(s);
  return compute_bus_load(frames, s.bitrates, s.cycle_rate_hz, s.max_load);
}

std::string describe_configuration(const BusSettings& s) {
  char buf[160];
  if (s.protocol == Protocol::pose) {
    std::snprintf(buf, sizeof buf, "pose mode, ");
  } else {
    std::snprintf(buf, sizeof buf, "joint mode, %zu drives, ", s.joint.node_ids.size());
  }
  std::string out = buf;
  if (s.can_fd) {
    std::snprintf(buf, sizeof buf, "CAN FD at %g/%g Mbit/s, %g Hz", s.bitrates.nominal_bps / 1e6,
                  s.bitrates.data_bps / 1e6, s.cycle_rate_hz);
  } else {
    std::snprintf(buf, sizeof buf, "classic CAN at %g Mbit/s, %g Hz", s.bitrates.nominal_bps / 1e6,
                  s.cycle_rate_hz);
  }
  return out + buf;
}

std::string check_settings(const BusSettings& s) {
  if (!(s.cycle_rate_hz > 0.0)) return "cycle rate must be positive";
  if (!(s.bitrates.nominal_bps > 0.0)) return "bitrate must be positive";
  if (s.can_fd && !(s.bitrates.data_bps >= s.bitrates.nominal_bps)) {
    return "CAN FD data bitrate must be at least the nominal bitrate";
  }
  if (s.protocol == Protocol::joint) {
    const std::string chain = kinematics::validate(s.joint.chain);
    if (!chain.empty()) return "kinematics: " + chain;
    if (static_cast<int>(s.joint.node_ids.size()) != s.joint.chain.dof()) {
      return "joint mode needs one drive node id per joint: " + std::to_string(s.joint.node_ids.size()) +
             " node ids for " + std::to_string(s.joint.chain.dof()) + " joints";
    }
    for (std::size_t i = 0; i < s.joint.node_ids.size(); ++i) {
      const auto id = s.joint.node_ids[i];
      if (id < 1 || id > canopen::kMaxNodeId) return "node id " + std::to_string(id) + " is not in 1..127";
      for (std::size_t k = 0; k < i; ++k) {
        if (s.joint.node_ids[k] == id) return "node id " + std::to_string(id) + " appears twice";
      }
    }
  } else if (s.pose.robot_node < 1 || s.pose.robot_node > canopen::kMaxNodeId) {
    return "robot node id " + std::to_string(s.pose.robot_node) + " is not in 1..127";
  }
  const BusLoad load = bus_load(s);
  if (!load.fits) {
    return "the bus cannot carry this configuration: " + describe_bus_load(load, describe_configuration(s)) +
           "; use CAN FD, a higher bitrate or a lower cycle rate";
  }
  return {};
}

}  // namespace ildvs::bus
