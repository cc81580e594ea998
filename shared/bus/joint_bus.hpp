// RobotBus in CiA 402 joint mode (cyclic synchronous position) over any FrameTransport. The first send()
// starts the drives (NMT start); every send() then walks each drive's state machine towards operation enabled
// through its controlword, turns the Cartesian target into joint targets with damped-least-squares IK within
// the joint position and velocity limits, and puts one RPDO per drive and a SYNC on the bus. poll() collects
// the TPDOs (statusword, actual position) into the measured pose (forward kinematics), consumes the drives'
// heartbeats and decodes EMCY messages. RT-safe: no allocation, no locks, no blocking.
//
// robot_status bits: 0..7 drive i in operation enabled, 8..15 drive i in fault.
#pragma once

#include <array>

#include "bus/bus_settings.hpp"
#include "bus/canopen.hpp"
#include "bus/clock.hpp"
#include "bus/frame_link.hpp"
#include "bus/robot_bus.hpp"

namespace ildvs::bus {

class JointBus final : public RobotBus {
 public:
  // The transport must outlive the bus. settings must pass check_settings().
  JointBus(FrameTransport& transport, const BusSettings& settings,
           clock::ClockFn clock = clock::monotonic_ns);

  bool send(const RobotCommand& command) noexcept override;
  bool poll(RobotFeedback& out) noexcept override;
  BusHealth health() const noexcept override { return link_.health(); }
  void reset() noexcept override;

  // The joint targets sent in the last cycle (rad), for tools and tests.
  const kinematics::JointVector& joint_targets() const { return q_target_; }

 private:
  struct Drive {
    std::uint8_t node = 0;
    std::uint16_t statusword = 0;
    bool seen = false;  // a TPDO arrived since start
    std::int64_t last_heartbeat_ns = 0;
    bool heartbeat_seen = false;
  };

  bool all_enabled() const noexcept;
  int index_of_tpdo(const CanFrame& f) const noexcept;
  void check_timeouts(std::int64_t now) noexcept;
  std::int32_t to_counts(double q) const noexcept;

  FrameLink link_;
  BusSettings settings_;
  clock::ClockFn clock_;
  int n_ = 0;
  std::array<Drive, kinematics::kMaxJoints> drives_{};
  kinematics::JointVector q_actual_;
  kinematics::JointVector q_target_;
  bool target_valid_ = false;  // q_target_ follows commands (all drives enabled at least once since start)
  bool started_ = false;       // NMT start sent
  bool fault_reset_ = false;   // send a fault reset controlword this cycle
  std::uint8_t sync_counter_ = 0;
  std::uint32_t updated_mask_ = 0;  // drives whose TPDO arrived since the last complete set
  std::int64_t start_ns_ = 0;
  std::int64_t last_feedback_ns_ = 0;
  std::uint64_t feedback_sequence_ = 0;
};

}  // namespace ildvs::bus
