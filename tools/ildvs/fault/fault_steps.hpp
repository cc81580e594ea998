// The steps every fault is made of, shared by the faults_*.cpp groups: reading the status stream (latest,
// watch, the states passed through), timing a reaction, judging the window's motion, the operator's way back
// after a latched fault, a rig that turns set-up failures into an ERROR instead of a verdict, and running a
// program to its exit for the start-up and file faults.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "fault_catalog.hpp"

namespace ildvs::tools::fault {

namespace fs = std::filesystem;

inline constexpr auto IDLE = ildvs_msgs_msg_Status_Constants_STATE_IDLE;
inline constexpr auto SERVOING = ildvs_msgs_msg_Status_Constants_STATE_SERVOING;
inline constexpr auto CONVERGED = ildvs_msgs_msg_Status_Constants_STATE_CONVERGED;
inline constexpr auto HOLD = ildvs_msgs_msg_Status_Constants_STATE_HOLD;
inline constexpr auto FAULT = ildvs_msgs_msg_Status_Constants_STATE_FAULT;
inline constexpr auto ACCEPTED = ildvs_msgs_msg_Status_Constants_ACK_ACCEPTED;
inline constexpr auto REJECTED = ildvs_msgs_msg_Status_Constants_ACK_REJECTED;

// The UDP rigs' robot watchdogs: 100 ms, not the robot PC's 20 ms, so that only the injected fault shows on a
// loaded 2-core CI machine (where a starved robot stand-in has exceeded 20 ms); docs/faults.md.
inline constexpr double kRobotWatchdogS = 0.1;

const char* state_name(std::uint8_t state);
bool moving_state(std::uint8_t state);  // servoing or converged
double ms_since(std::int64_t from_ns, std::int64_t to_ns);
RigSpec rig_in(const std::string& dir);  // the default rig: scripted features, loopback robot

template <std::size_t N>
std::string str(const char (&text)[N]) {
  return std::string(msg::text(text));
}

std::string format(const char* fmt, auto... args) {
  char text[512];
  std::snprintf(text, sizeof text, fmt, args...);
  return text;
}

// How far a status counter rose from `before` to `after`, for a "%llu" in a measurement.
template <typename Counter>
unsigned long long rise(const msg::Status& before, const msg::Status& after, Counter msg::Status::*counter) {
  return static_cast<unsigned long long>(after.*counter - before.*counter);
}

// Receives status for `d` (the time a fault is given to show its effect, not a synchronisation).
void watch(DemoOperator& op, std::chrono::milliseconds d);
const msg::Status& latest(DemoOperator& op);
// watch(op, d), then latest(op): the status a fault's effect is judged on.
const msg::Status& latest_after(DemoOperator& op, std::chrono::milliseconds d);
// The states the controller went through from `from` on, in order, without repeats ("servoing -> hold").
std::string state_path(const std::vector<ReceivedStatus>& history, std::size_t from);
const msg::Status* first_where(const std::vector<ReceivedStatus>& history, std::size_t from,
                               const std::function<bool(const msg::Status&)>& pred);
// Servoing or converged in every status from `from` on: the fault did not stop the loop.
bool stayed_moving(const std::vector<ReceivedStatus>& history, std::size_t from);
// The motion, the controller's liveness and the verdict's last two conditions, for a rig's window.
void close_window(FaultRig& rig, std::size_t from, FaultResult& r);
// reset, arm and start again on fresh valid features: the operator's way back after a latched fault.
std::string recover(FaultRig& rig);

// Builds the rig and runs `body(rig, result)`; a rig that cannot be set up is an ERROR, not a verdict.
template <typename Body>
FaultResult with_rig(const FaultEnv& env, const RigSpec& spec, Body body) {
  FaultResult r;
  try {
    FaultRig rig(env, spec);
    body(rig, r);
  } catch (const std::exception& e) {
    r.pass = false;
    r.error = e.what();
  }
  return r;
}

struct Exit {
  int code = -1;  // -1: killed after 30 s
  std::string log;
};
Exit run_to_exit(const std::string& name, const std::vector<std::string>& argv, const std::string& log_path);
// The run's configs written as for a rig, without starting anything.
DemoConfigFiles configs_only(const FaultEnv& env, const std::string& dir, const std::string& scheme,
                             const std::string& model);
std::string first_line_with(const std::string& log, const std::string& needle);
std::string last_line(const std::string& log);

}  // namespace ildvs::tools::fault
