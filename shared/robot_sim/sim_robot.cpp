#include "robot_sim/sim_robot.hpp"

#include "robot_sim/joint_robot.hpp"
#include "robot_sim/pose_robot.hpp"

namespace ildvs::robot_sim {

bool SimRobot::drop_this_cycle(std::uint64_t cycle) const {
  return faults_.silent || every(faults_.drop_feedback_every, cycle);
}

bool SimRobot::heartbeat_due(std::int64_t now_ns) {
  if (faults_.silent || now_ns < next_heartbeat_ns_) return false;
  next_heartbeat_ns_ = now_ns + heartbeat_period_ns_;
  ++stats_.heartbeats;
  return true;
}

std::unique_ptr<SimRobot> make_sim_robot(const SimSettings& s) {
  if (s.bus.protocol == bus::Protocol::joint) return std::make_unique<JointRobot>(s);
  return std::make_unique<PoseRobot>(s);
}

}  // namespace ildvs::robot_sim
