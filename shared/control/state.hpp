// The controller's states, the reasons it changes state and the latched fault bits (docs/design.md §5).
#pragma once

#include <cstdint>
#include <string_view>

namespace ildvs::control {

enum class State : std::uint8_t { idle, armed, servoing, converged, hold, fault };

// Why the last transition happened (also why a command was refused, where it applies).
enum class Reason : std::uint8_t {
  none,
  startup,
  arm_command,
  start_command,
  stop_command,
  reset_command,
  converged,         // η under the threshold for the dwell time
  features_stale,    // no accepted features for feature_timeout_s
  target_lost,       // perception reports the target lost
  features_resumed,  // fresh features again and auto_resume is on
  liveliness_lost,   // the perception writer's DDS liveliness was lost while servoing or holding
  non_finite,        // NaN/Inf reached the gate or came from the robot
  feedback_timeout,  // no robot feedback for feedback_timeout_s
  overrun_streak,    // too many consecutive deadline overruns
  bus_fault,         // the robot bus reported a fault
  tracking_error,    // the robot is too far from the commanded pose
  law_failed,        // the VS law refused its inputs (bad depth, invalid parameters)
  sigma_failed,      // the NODE integrator failed
  shutdown,          // SIGTERM/SIGINT: decelerate and exit
  imitation_done,    // IIL: the NODE's imitation ended (τ past 1, σ faded out)
  node_envelope,     // IIL: the NODE's belief left the demonstrations' envelope, so σ faded out
};

// Latched faults; the values match the Status_ wire constants FAULT_* (shared/dds IDL).
enum FaultBit : std::uint32_t {
  fault_none = 0,
  fault_non_finite = 1u << 0,
  fault_feedback_timeout = 1u << 1,
  fault_overrun_streak = 1u << 2,
  fault_bus = 1u << 3,
  fault_liveliness_lost = 1u << 4,
  fault_workspace = 1u << 5,
  fault_internal = 1u << 31,  // law or NODE failure, tracking error
};

constexpr std::string_view to_string(State s) {
  switch (s) {
    case State::idle:
      return "idle";
    case State::armed:
      return "armed";
    case State::servoing:
      return "servoing";
    case State::converged:
      return "converged";
    case State::hold:
      return "hold";
    case State::fault:
      return "fault";
  }
  return "unknown";
}

constexpr std::string_view to_string(Reason r) {
  switch (r) {
    case Reason::none:
      return "none";
    case Reason::startup:
      return "startup";
    case Reason::arm_command:
      return "arm command";
    case Reason::start_command:
      return "start command";
    case Reason::stop_command:
      return "stop command";
    case Reason::reset_command:
      return "reset command";
    case Reason::converged:
      return "converged";
    case Reason::features_stale:
      return "features stale";
    case Reason::target_lost:
      return "target lost";
    case Reason::features_resumed:
      return "features resumed";
    case Reason::liveliness_lost:
      return "perception liveliness lost";
    case Reason::non_finite:
      return "non-finite value";
    case Reason::feedback_timeout:
      return "robot feedback timeout";
    case Reason::overrun_streak:
      return "deadline overrun streak";
    case Reason::bus_fault:
      return "robot bus fault";
    case Reason::tracking_error:
      return "tracking error";
    case Reason::law_failed:
      return "control law failed";
    case Reason::sigma_failed:
      return "NODE integrator failed";
    case Reason::shutdown:
      return "shutdown";
    case Reason::imitation_done:
      return "imitation done";
    case Reason::node_envelope:
      return "NODE belief outside its envelope";
  }
  return "unknown";
}

constexpr FaultBit fault_bit_for(Reason r) {
  switch (r) {
    case Reason::non_finite:
      return fault_non_finite;
    case Reason::feedback_timeout:
      return fault_feedback_timeout;
    case Reason::overrun_streak:
      return fault_overrun_streak;
    case Reason::bus_fault:
      return fault_bus;
    case Reason::liveliness_lost:
      return fault_liveliness_lost;
    default:
      return fault_internal;
  }
}

}  // namespace ildvs::control
