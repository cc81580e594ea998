#include "robot_sim/joint_robot.hpp"

#include <algorithm>
#include <cmath>

#include "kinematics/franka_panda.hpp"

namespace ildvs::robot_sim {

using namespace ildvs::bus;
using canopen::DriveState;

JointRobot::JointRobot(const SimSettings& s) : settings_(s), n_(s.bus.joint.chain.dof()) {
  heartbeat_period_ns_ = static_cast<std::int64_t>(s.bus.heartbeat_period_s * 1e9);
  q_ = kinematics::clamp_to_limits(
      s.bus.joint.chain, n_ == 7 ? kinematics::franka_panda_ready() : kinematics::JointVector::Zero(n_));
  for (int i = 0; i < n_; ++i)
    drives_[i].target = q_(i);
}

Pose JointRobot::pose() const {
  return kinematics::forward_kinematics(settings_.bus.joint.chain, q_);
}

int JointRobot::joint_of_node(std::uint8_t node) const {
  for (int i = 0; i < n_; ++i) {
    if (settings_.bus.joint.node_ids[i] == node) return i;
  }
  return -1;
}

std::uint16_t JointRobot::statusword(const Drive& d) const {
  switch (d.state) {
    case DriveState::switch_on_disabled:
      return canopen::kStatusSwitchOnDisabled;
    case DriveState::ready_to_switch_on:
      return canopen::kStatusReadyToSwitchOn;
    case DriveState::switched_on:
      return canopen::kStatusSwitchedOn | canopen::kStatusVoltageEnabled;
    case DriveState::operation_enabled:
      return canopen::kStatusOperationEnabled | canopen::kStatusVoltageEnabled;
    case DriveState::fault:
      return canopen::kStatusFault;
    default:
      return 0;
  }
}

void JointRobot::on_controlword(Drive& d, std::uint16_t c, int joint, std::vector<CanFrame>& out) {
  const bool reset_edge = (c & 0x80u) && !(d.last_control & 0x80u);
  d.last_control = c;
  if (d.state == DriveState::fault) {
    if (reset_edge) {
      d.state = DriveState::switch_on_disabled;
      out.push_back(canopen::encode_emergency({settings_.bus.joint.node_ids[joint], 0x0000, 0x00, {}}));
    }
    return;
  }
  const std::uint16_t cmd = c & 0x8Fu;
  if ((cmd & 0x02u) == 0) {  // disable voltage
    d.state = DriveState::switch_on_disabled;
  } else if (cmd == canopen::kControlShutdown) {
    d.state = DriveState::ready_to_switch_on;
  } else if (cmd == canopen::kControlSwitchOn) {
    if (d.state != DriveState::switch_on_disabled) d.state = DriveState::switched_on;
  } else if (cmd == canopen::kControlEnableOperation) {
    if (d.state == DriveState::switched_on || d.state == DriveState::operation_enabled) {
      if (d.state != DriveState::operation_enabled) d.target = q_(joint);  // no jump on enable
      d.state = DriveState::operation_enabled;
    }
  }
}

void JointRobot::inject_drive_fault(int joint, std::uint16_t code, std::vector<CanFrame>& out) {
  drives_[joint].state = DriveState::fault;
  out.push_back(canopen::encode_emergency({settings_.bus.joint.node_ids[joint], code, 0x01, {}}));
}

void JointRobot::boot(std::vector<CanFrame>& out) {
  if (booted_ || faults_.silent) return;
  booted_ = true;
  for (int i = 0; i < n_; ++i) {
    out.push_back(canopen::encode_heartbeat(settings_.bus.joint.node_ids[i], canopen::NmtState::boot_up));
  }
}

void JointRobot::on_frame(const CanFrame& f, std::vector<CanFrame>& out) {
  boot(out);  // a drive announces itself before it answers anything
  if (f.error || f.extended) return;
  if (f.id == canopen::kNmtId) {
    for (int i = 0; i < n_; ++i) {
      const auto cmd = canopen::decode_nmt(f, settings_.bus.joint.node_ids[i]);
      if (!cmd) continue;
      Drive& d = drives_[i];
      switch (*cmd) {
        case canopen::NmtCommand::start:
          d.nmt = canopen::NmtState::operational;
          break;
        case canopen::NmtCommand::stop:
          d.nmt = canopen::NmtState::stopped;
          break;
        case canopen::NmtCommand::enter_pre_operational:
          d.nmt = canopen::NmtState::pre_operational;
          break;
        case canopen::NmtCommand::reset_node:
        case canopen::NmtCommand::reset_communication:
          d.nmt = canopen::NmtState::pre_operational;
          d.state = DriveState::switch_on_disabled;
          if (!faults_.silent) {
            out.push_back(
                canopen::encode_heartbeat(settings_.bus.joint.node_ids[i], canopen::NmtState::boot_up));
          }
          break;
      }
    }
    return;
  }
  if (f.id == canopen::kSyncId) {
    const std::uint64_t cycle = stats_.syncs;
    bool any_operational = false, all_commanded = true;
    for (int i = 0; i < n_; ++i) {
      if (drives_[i].nmt != canopen::NmtState::operational) continue;
      any_operational = true;
      all_commanded = all_commanded && drives_[i].rpdo_since_sync;
    }
    if (!any_operational) return;  // PDOs are only exchanged in operational
    ++stats_.syncs;
    if (all_commanded) {
      ++stats_.commands;
    } else {
      ++stats_.missing_commands;
    }
    const double dt = settings_.cycle_s;
    const double gain = 1.0 - std::exp(-dt / settings_.dynamics.time_constant_s);
    for (int i = 0; i < n_; ++i) {
      Drive& d = drives_[i];
      d.rpdo_since_sync = false;
      if (d.state != DriveState::operation_enabled) continue;
      const auto& limits = settings_.bus.joint.chain.joints[i];
      const double step = limits.max_velocity * dt;
      q_(i) = std::clamp(q_(i) + std::clamp(gain * (d.target - q_(i)), -step, step), limits.min, limits.max);
    }
    if (drop_this_cycle(cycle)) return;
    for (int i = 0; i < n_; ++i) {
      if (drives_[i].nmt != canopen::NmtState::operational) continue;
      const canopen::Tpdo1 pdo{
          statusword(drives_[i]),
          static_cast<std::int32_t>(std::lround(q_(i) * settings_.bus.joint.counts_per_rad))};
      out.push_back(canopen::encode_tpdo1(settings_.bus.joint.node_ids[i], pdo, settings_.bus.can_fd));
    }
    ++stats_.feedback_sets;
    return;
  }
  if (f.id > canopen::kRpdo1Base && f.id <= canopen::kRpdo1Base + canopen::kMaxNodeId) {
    const int i = joint_of_node(static_cast<std::uint8_t>(f.id - canopen::kRpdo1Base));
    if (i < 0) return;
    Drive& d = drives_[i];
    if (d.nmt != canopen::NmtState::operational) return;
    const auto pdo = canopen::decode_rpdo1(f, settings_.bus.joint.node_ids[i]);
    if (!pdo) {
      ++stats_.rejected;
      return;
    }
    d.rpdo_since_sync = true;
    on_controlword(d, pdo->controlword, i, out);
    if (d.state == DriveState::operation_enabled)
      d.target = pdo->target_position / settings_.bus.joint.counts_per_rad;
  }
}

void JointRobot::tick(std::int64_t now_ns, std::vector<CanFrame>& out) {
  boot(out);
  if (heartbeat_due(now_ns)) {
    for (int i = 0; i < n_; ++i)
      out.push_back(canopen::encode_heartbeat(settings_.bus.joint.node_ids[i], drives_[i].nmt));
  }
}

}  // namespace ildvs::robot_sim
