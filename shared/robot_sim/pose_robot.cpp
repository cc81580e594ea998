#include "robot_sim/pose_robot.hpp"

#include <algorithm>
#include <cmath>

#include "bus/canopen.hpp"
#include "bus/pose_protocol.hpp"
#include "core/so3.hpp"
#include "kinematics/franka_panda.hpp"

namespace ildvs::robot_sim {

using namespace ildvs::bus;

PoseRobot::PoseRobot(const SimSettings& s) : settings_(s) {
  heartbeat_period_ns_ = static_cast<std::int64_t>(s.bus.heartbeat_period_s * 1e9);
  // Start where a Panda in its ready pose would be, so pose and joint mode begin at the same place.
  pose_ = s.initial
              ? *s.initial
              : kinematics::forward_kinematics(kinematics::franka_panda(), kinematics::franka_panda_ready());
  target_ = pose_;
}

void PoseRobot::on_frame(const CanFrame& f, std::vector<CanFrame>& out) {
  if (f.error) return;
  if (canopen::decode_sync(f)) {
    on_sync(out);
    return;
  }
  const bool fd = settings_.bus.can_fd;
  const bool is_target = fd ? f.id == pose::kTargetFdId
                            : (f.id == pose::kTargetPositionId || f.id == pose::kTargetOrientationId);
  if (!is_target) return;
  const std::uint8_t want_len = fd ? pose::kFdLength : 8;
  if (f.len != want_len || !e2e_crc_ok(f)) {
    ++stats_.rejected;
    return;
  }
  const std::uint8_t counter = e2e_counter(f);
  if (fd) {
    const Pose p = pose::decode_pose_fd(f);
    pending_position_ = p.position;
    pending_orientation_ = p.orientation;
    have_position_ = have_orientation_ = true;
    position_counter_ = orientation_counter_ = counter;
    pending_enable_ = pose::decode_enable(f);
  } else if (f.id == pose::kTargetPositionId) {
    pending_position_ = pose::decode_position(f);
    pending_enable_ = pose::decode_enable(f);
    have_position_ = true;
    position_counter_ = counter;
  } else {
    pending_orientation_ = pose::decode_orientation(f);
    have_orientation_ = true;
    orientation_counter_ = counter;
  }
}

void PoseRobot::integrate(const Pose& target) {
  const double dt = settings_.cycle_s;
  const double gain = 1.0 - std::exp(-dt / settings_.dynamics.time_constant_s);
  Eigen::Vector3d dp = gain * (target.position - pose_.position);
  const double max_dp = settings_.dynamics.max_linear_velocity * dt;
  if (dp.norm() > max_dp) dp *= max_dp / dp.norm();
  pose_.position += dp;
  Eigen::Vector3d dphi = gain * rotation_vector(target.orientation * pose_.orientation.conjugate());
  const double max_dphi = settings_.dynamics.max_angular_velocity * dt;
  if (dphi.norm() > max_dphi) dphi *= max_dphi / dphi.norm();
  pose_.orientation = (from_rotation_vector(dphi) * pose_.orientation).normalized();
}

void PoseRobot::on_sync(std::vector<CanFrame>& out) {
  const std::uint64_t cycle = stats_.syncs++;
  const bool complete = have_position_ && have_orientation_ && position_counter_ == orientation_counter_;
  if (complete) {
    if (command_counter_.check(position_counter_) == CounterCheck::Result::skipped) {
      stats_.command_gaps += command_counter_.missed();
    }
    ++stats_.commands;
    any_command_ = true;
    last_command_counter_ = position_counter_;
    target_.position = pending_position_;
    target_.orientation = pending_orientation_;
    enable_ = pending_enable_;
  } else if (any_command_ || have_position_ || have_orientation_) {
    ++stats_.missing_commands;
  }
  have_position_ = have_orientation_ = false;
  integrate(enable_ ? target_ : pose_);

  const std::uint8_t counter = feedback_counter_;
  feedback_counter_ = static_cast<std::uint8_t>((feedback_counter_ + 1) & 0x0F);
  if (drop_this_cycle(cycle)) return;
  if (every(faults_.corrupt_counter_every, cycle))
    counter_skew_ = static_cast<std::uint8_t>(counter_skew_ + 1);
  const auto sent_counter = static_cast<std::uint8_t>((counter + counter_skew_) & 0x0F);

  pose::PoseFrames frames;
  pose::encode_pose(pose_, pose::Direction::measured, settings_.bus.can_fd, sent_counter, false, frames);
  pose::Status status;
  status.state = !any_command_ ? pose::RobotState::standby
                               : (enable_ ? pose::RobotState::following : pose::RobotState::holding);
  status.last_command_counter = last_command_counter_;
  status.rejected_commands = static_cast<std::uint8_t>(std::min<std::uint64_t>(stats_.rejected, 255));
  for (std::uint8_t i = 0; i < frames.count; ++i)
    out.push_back(frames.frames[i]);
  out.push_back(pose::encode_status(status, sent_counter));
  if (every(faults_.corrupt_checksum_every, cycle)) out.back().data[0] ^= 0x5A;
  ++stats_.feedback_sets;
}

void PoseRobot::tick(std::int64_t now_ns, std::vector<CanFrame>& out) {
  if (heartbeat_due(now_ns)) {
    out.push_back(canopen::encode_heartbeat(settings_.bus.pose.robot_node, canopen::NmtState::operational));
  }
}

}  // namespace ildvs::robot_sim
