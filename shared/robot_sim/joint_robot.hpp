// The robot side of CiA 402 joint mode: one simulated drive per joint with its NMT and CiA 402 state
// machines; on SYNC every operational, enabled drive moves towards its target within its velocity and
// position limits and answers with its TPDO; heartbeats at the producer period; EMCY on an injected drive
// fault.
#pragma once

#include <array>

#include "bus/canopen.hpp"
#include "kinematics/dh_chain.hpp"
#include "robot_sim/sim_robot.hpp"

namespace ildvs::robot_sim {

class JointRobot final : public SimRobot {
 public:
  explicit JointRobot(const SimSettings& settings);
  void on_frame(const bus::CanFrame& frame, std::vector<bus::CanFrame>& out) override;
  void tick(std::int64_t now_ns, std::vector<bus::CanFrame>& out) override;
  Pose pose() const override;

  // A drive fault: the drive goes to fault and sends EMCY `code` (e.g. 0x2310 over-current).
  void inject_drive_fault(int joint, std::uint16_t code, std::vector<bus::CanFrame>& out);
  const kinematics::JointVector& joints() const { return q_; }
  bus::canopen::DriveState drive_state(int joint) const { return drives_[joint].state; }
  bus::canopen::NmtState nmt_state(int joint) const { return drives_[joint].nmt; }

 private:
  struct Drive {
    bus::canopen::NmtState nmt = bus::canopen::NmtState::pre_operational;
    bus::canopen::DriveState state = bus::canopen::DriveState::switch_on_disabled;
    std::uint16_t last_control = 0;
    double target = 0.0;
    bool rpdo_since_sync = false;
  };
  void boot(std::vector<bus::CanFrame>& out);
  void on_controlword(Drive& d, std::uint16_t control, int joint, std::vector<bus::CanFrame>& out);
  std::uint16_t statusword(const Drive& d) const;
  int joint_of_node(std::uint8_t node) const;

  SimSettings settings_;
  int n_ = 0;
  std::array<Drive, kinematics::kMaxJoints> drives_{};
  kinematics::JointVector q_;
  bool booted_ = false;
};

}  // namespace ildvs::robot_sim
