// The controller's states, the reasons it changes state and the latched fault bits (docs/design.md §5).
#pragma once

#include <cstdint>
#include <string_view>

#include "names/enum_names.hpp"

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
  converged,             // η under the threshold for the dwell time
  features_stale,        // no accepted features for feature_timeout_s
  target_lost,           // perception reports the target lost
  features_resumed,      // fresh features again and auto_resume is on
  liveliness_lost,       // the perception writer's DDS liveliness was lost while servoing or holding
  non_finite,            // NaN/Inf reached the gate or came from the robot
  feedback_timeout,      // no robot feedback for feedback_timeout_s
  late_cycle,            // one cycle started later than loop.max_late_periods after its deadline
  overrun_rate,          // too many deadline overruns within loop.overrun_window_s
  bus_fault,             // the robot bus reported a fault
  tracking_error,        // the robot is too far from the commanded pose
  law_failed,            // the VS law refused its inputs (bad depth, invalid parameters)
  sigma_failed,          // the NODE integrator failed
  shutdown,              // SIGTERM/SIGINT: decelerate and exit
  imitation_done,        // IIL: the NODE's imitation ended (τ past 1, σ faded out)
  node_envelope,         // IIL: the NODE's belief left the demonstrations' envelope, so σ faded out
  measured_overspeed,    // the robot's measured motion exceeded the gate's velocity limits by the margin
  workspace_left,        // the robot's measured position left the workspace box by more than the margin
  feedback_from_future,  // robot feedback stamped after the cycle that reads it: the bus's clock is wrong
};

// Latched faults; the values match the Status_ wire constants FAULT_* (shared/dds IDL).
enum FaultBit : std::uint32_t {
  fault_none = 0,
  fault_non_finite = 1u << 0,
  fault_feedback_timeout = 1u << 1,
  fault_loop_timing = 1u << 2,  // a late cycle or too many overruns in a window (TimingWatch)
  fault_bus = 1u << 3,
  fault_liveliness_lost = 1u << 4,
  fault_workspace = 1u << 5,
  fault_measured_motion = 1u << 6,
  fault_internal = 1u << 31,  // law or NODE failure, tracking error
};

inline constexpr names::EnumName<State> state_names[] = {
    {State::idle, "idle"},           {State::armed, "armed"}, {State::servoing, "servoing"},
    {State::converged, "converged"}, {State::hold, "hold"},   {State::fault, "fault"}};
static_assert(names::enum_names_complete(state_names, State::fault));

constexpr std::string_view to_string(State s) {
  return names::enum_name(state_names, s);
}

inline constexpr names::EnumName<Reason> reason_names[] = {
    {Reason::none, "none"},
    {Reason::startup, "startup"},
    {Reason::arm_command, "arm command"},
    {Reason::start_command, "start command"},
    {Reason::stop_command, "stop command"},
    {Reason::reset_command, "reset command"},
    {Reason::converged, "converged"},
    {Reason::features_stale, "features stale"},
    {Reason::target_lost, "target lost"},
    {Reason::features_resumed, "features resumed"},
    {Reason::liveliness_lost, "perception liveliness lost"},
    {Reason::non_finite, "non-finite value"},
    {Reason::feedback_timeout, "robot feedback timeout"},
    {Reason::late_cycle, "control cycle started late"},
    {Reason::overrun_rate, "deadline overruns"},
    {Reason::bus_fault, "robot bus fault"},
    {Reason::tracking_error, "tracking error"},
    {Reason::law_failed, "control law failed"},
    {Reason::sigma_failed, "NODE integrator failed"},
    {Reason::shutdown, "shutdown"},
    {Reason::imitation_done, "imitation done"},
    {Reason::node_envelope, "NODE belief outside its envelope"},
    {Reason::measured_overspeed, "measured motion over the limits"},
    {Reason::workspace_left, "robot outside the workspace"},
    {Reason::feedback_from_future, "robot feedback from the future"}};
static_assert(names::enum_names_complete(reason_names, Reason::feedback_from_future));

constexpr std::string_view to_string(Reason r) {
  return names::enum_name(reason_names, r);
}

constexpr FaultBit fault_bit_for(Reason r) {
  switch (r) {
    case Reason::non_finite:
      return fault_non_finite;
    case Reason::feedback_timeout:
      return fault_feedback_timeout;
    case Reason::late_cycle:
    case Reason::overrun_rate:
      return fault_loop_timing;
    case Reason::feedback_from_future:
      return fault_feedback_timeout;
    case Reason::measured_overspeed:
      return fault_measured_motion;
    case Reason::workspace_left:
      return fault_workspace;
    case Reason::bus_fault:
      return fault_bus;
    case Reason::liveliness_lost:
      return fault_liveliness_lost;
    default:
      return fault_internal;
  }
}

}  // namespace ildvs::control
