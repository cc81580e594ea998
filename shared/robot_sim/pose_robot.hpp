// The robot side of pose mode (bus/pose_protocol.hpp): targets in, measured pose and status out on every
// SYNC.
#pragma once

#include "bus/e2e.hpp"
#include "robot_sim/sim_robot.hpp"

namespace ildvs::robot_sim {

class PoseRobot final : public SimRobot {
 public:
  explicit PoseRobot(const SimSettings& settings);
  void on_frame(const bus::CanFrame& frame, std::vector<bus::CanFrame>& out) override;
  void tick(std::int64_t now_ns, std::vector<bus::CanFrame>& out) override;
  Pose pose() const override { return pose_; }

 private:
  void on_sync(std::vector<bus::CanFrame>& out);
  void integrate(const Pose& target);

  SimSettings settings_;
  Pose pose_;
  Pose target_;
  bool enable_ = false;
  // Target frames received since the last SYNC (classic: position and orientation must share the counter).
  bool have_position_ = false, have_orientation_ = false;
  std::uint8_t position_counter_ = 0, orientation_counter_ = 0;
  Eigen::Vector3d pending_position_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond pending_orientation_ = Eigen::Quaterniond::Identity();
  bool pending_enable_ = false;
  bool any_command_ = false;
  bus::CounterCheck command_counter_;
  std::uint8_t last_command_counter_ = 0;
  std::uint8_t feedback_counter_ = 0;
  std::uint8_t counter_skew_ = 0;  // accumulated by corrupt_counter injection
};

}  // namespace ildvs::robot_sim
