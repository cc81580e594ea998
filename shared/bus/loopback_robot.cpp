#include "bus/loopback_robot.hpp"

#include <cmath>

namespace ildvs::bus {

LoopbackRobot::LoopbackRobot(const LoopbackRobotConfig& config, clock::ClockFn clock)
    : config_(config), clock_(clock), start_ns_(clock()), last_ns_(start_ns_), measured_(config.initial) {}

bool LoopbackRobot::send(const RobotCommand& command) noexcept {
  const double elapsed = static_cast<double>(clock_() - start_ns_) * 1e-9;
  if (config_.fault_after_s >= 0.0 && elapsed >= config_.fault_after_s) health_.faults |= config_.fault_bits;
  if (!command.target.position.allFinite() || !command.target.orientation.coeffs().allFinite()) {
    // A real drive would reject the frame; so does this one, and says so.
    ++health_.errors;
    health_.faults |= bus_fault_io_error;
    return false;
  }
  advance(clock_());  // the previous command acted until now
  command_ = command;
  have_command_ = true;
  ++health_.frames_sent;
  return true;
}

void LoopbackRobot::advance(std::int64_t now_ns) noexcept {
  const double dt = static_cast<double>(now_ns - last_ns_) * 1e-9;
  last_ns_ = now_ns;
  if (!have_command_ || !command_.enabled || dt <= 0.0) return;
  // Exact discretisation of ẋ = (target − x)/τ over dt; orientation along the shortest arc.
  const double k = config_.time_constant_s > 0.0 ? 1.0 - std::exp(-dt / config_.time_constant_s) : 1.0;
  measured_.position += k * (command_.target.position - measured_.position);
  measured_.orientation = measured_.orientation.slerp(k, command_.target.orientation).normalized();
}

bool LoopbackRobot::poll(RobotFeedback& out) noexcept {
  const std::int64_t now = clock_();
  const double elapsed = static_cast<double>(now - start_ns_) * 1e-9;
  if (config_.silent_after_s >= 0.0 && elapsed >= config_.silent_after_s) return false;
  advance(now);
  out.sequence = ++feedback_sequence_;
  out.stamp_ns = now;
  out.measured = measured_;
  out.robot_status = (have_command_ && command_.enabled) ? 1u : 0u;
  ++health_.frames_received;
  return true;
}

void LoopbackRobot::reset() noexcept {
  health_.faults = bus_fault_none;
  // A reset clears injected faults for good, like an operator fixing the cause.
  config_.fault_after_s = -1.0;
}

}  // namespace ildvs::bus
