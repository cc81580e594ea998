// A robot that lives inside the controller process: it takes each command and moves its measured pose towards
// the commanded target with a first-order lag, so tests and the demo run the whole loop without hardware. It
// is a real RobotBus backend (it is selected in config like the SocketCAN one), not a test double.
//
// Time comes from a clock function (CLOCK_MONOTONIC by default), so the robot moves in real time between
// polls and a test can drive it with a simulated clock.
#pragma once

#include <cstdint>

#include "bus/clock.hpp"
#include "bus/robot_bus.hpp"

namespace ildvs::bus {

struct LoopbackRobotConfig {
  Pose initial;  // base_T_ee at start-up
  double time_constant_s =
      0.01;  // first-order lag of the measured pose behind the target (0: follows exactly)
  // Fault injection for tests of the daemon's watchdogs: after this many seconds the robot stops answering
  // (feedback timeout), or reports this bus fault. Negative: never.
  double silent_after_s = -1.0;
  double fault_after_s = -1.0;
  std::uint32_t fault_bits = bus_fault_robot_emergency;
};

class LoopbackRobot final : public RobotBus {
 public:
  explicit LoopbackRobot(const LoopbackRobotConfig& config, clock::ClockFn clock = &clock::monotonic_ns);

  bool send(const RobotCommand& command) noexcept override;
  bool poll(RobotFeedback& out) noexcept override;
  BusHealth health() const noexcept override { return health_; }
  void reset() noexcept override;

  const Pose& measured() const { return measured_; }

 private:
  void advance(std::int64_t now_ns) noexcept;

  LoopbackRobotConfig config_;
  clock::ClockFn clock_;
  std::int64_t start_ns_;
  std::int64_t last_ns_;
  Pose measured_;
  RobotCommand command_;
  bool have_command_ = false;
  std::uint64_t feedback_sequence_ = 0;
  BusHealth health_;
};

}  // namespace ildvs::bus
