// RobotBus in pose mode over any FrameTransport: each send() puts the target frames and a SYNC on the bus;
// poll() reads the robot's measured pose, status and heartbeat, checks CRC and counter of every frame, and
// raises faults for corrupt, missing or late feedback. RT-safe: no allocation, no locks, no blocking.
#pragma once

#include "bus/bus_settings.hpp"
#include "bus/clock.hpp"
#include "bus/e2e.hpp"
#include "bus/frame_link.hpp"
#include "bus/pose_protocol.hpp"
#include "bus/robot_bus.hpp"

namespace ildvs::bus {

class PoseBus final : public RobotBus {
 public:
  // The transport must outlive the bus.
  PoseBus(FrameTransport& transport, const BusSettings& settings, clock::ClockFn clock = clock::monotonic_ns);

  bool send(const RobotCommand& command) noexcept override;
  bool poll(RobotFeedback& out) noexcept override;
  BusHealth health() const noexcept override { return link_.health(); }
  void reset() noexcept override;

 private:
  void check_timeouts(std::int64_t now) noexcept;

  FrameLink link_;
  BusSettings settings_;
  clock::ClockFn clock_;
  pose::FeedbackAssembler assembler_;
  CounterCheck feedback_counter_;
  std::uint8_t command_counter_ = 0;
  std::uint8_t sync_counter_ = 0;
  bool started_ = false;
  std::int64_t last_feedback_ns_ = 0;
  std::int64_t last_heartbeat_ns_ = 0;
  std::uint64_t feedback_sequence_ = 0;
};

}  // namespace ildvs::bus
