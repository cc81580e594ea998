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
#include <optional>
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

// The rigs' robot feedback watchdogs and the loop's timing bound: 250 ms, not the robot PC's 20 ms and 3 ms.
// These VMs freeze now and then for up to 100 ms as a whole when the host throttles them (cyclictest beside
// the daemon: both max 100.0 to 100.5 ms, at load 7, docs/faults.md), which no process inside can prevent;
// a bound above that leaves only the injected fault to show. The stalls and hogs that must trip it are well
// beyond it (400 and 500 ms).
inline constexpr double kRobotWatchdogS = 0.25;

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
// The fault did not stop the loop: servoing or converged in every status from `from` on, but for holds on
// stale features (the host starving the features' path for longer than features.timeout_s: what the
// daemon promises then is a hold, and a resume once they are fresh; the rigs run with auto_resume). No fault,
// no idle, no hold for any other reason.
bool stayed_moving(const std::vector<ReceivedStatus>& history, std::size_t from);
// The motion, the controller's liveness and the verdict's last two conditions, for a rig's window.
void close_window(FaultRig& rig, std::size_t from, FaultResult& r);
// reset, arm and start again on fresh valid features: the operator's way back after a latched fault.
std::string recover(FaultRig& rig);

// A command writer of its own, for commands the operator's tools would never send: a stamp off by seconds, a
// sender nobody knows, none at all. Throws when it matches no controller within 5 s.
class CommandSender {
 public:
  CommandSender(const dds::Settings& settings, const std::string& name);
  struct Sent {
    std::optional<msg::Status> ack;  // the status acknowledging it; nullopt: none within the timeout
    std::int64_t written_ns = 0;     // CLOCK_REALTIME when it was written
  };
  // Writes `verb` stamped `stamp_offset_ns` off the wall clock, from `sender`, and waits for its
  // acknowledgement in `op`'s status stream.
  Sent send(DemoOperator& op, const std::string& verb, std::int64_t stamp_offset_ns,
            const std::string& sender, std::chrono::milliseconds timeout);

 private:
  dds::Participant participant_;
  dds::Writer<msg::Command> writer_;
  std::uint64_t base_;  // request ids of this writer: the pid in the high half
  std::uint64_t seq_ = 0;
};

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
