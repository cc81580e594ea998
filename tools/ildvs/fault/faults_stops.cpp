// The stop faults: a stop must act whatever its stamp and whoever sends it (docs/design.md §5.5), and a
// second SIGTERM during the stop ramp must not cut it short.
#include <signal.h>

#include <array>
#include <chrono>
#include <string>

#include "clock/clock.hpp"
#include "fault_groups.hpp"
#include "fault_steps.hpp"

namespace ildvs::tools::fault {
namespace {

using namespace std::chrono_literals;

// One stop into a servoing rig from `sender`, stamped `offset_ns` off the wall clock: it must be accepted
// and the controller idle, the reaction timed from the write to the first idle status.
struct StopOutcome {
  bool acted = false;
  std::string text;
};
StopOutcome stop_into(FaultRig& rig, CommandSender& sender, std::int64_t offset_ns, const std::string& who,
                      FaultResult& r) {
  auto& op = rig.op();
  const CommandSender::Sent sent = sender.send(op, "stop", offset_ns, who, 3s);
  const auto idle = op.wait_status([](const msg::Status& s) { return s.state == IDLE; }, 3s);
  const double ms = idle ? ms_since(sent.written_ns, idle->stamp_ns) : kUntimed;
  if (!std::isnan(ms)) r.reaction_ms = std::isnan(r.reaction_ms) ? ms : std::max(r.reaction_ms, ms);
  StopOutcome o;
  o.acted = sent.ack && sent.ack->ack_result == ACCEPTED && idle;
  o.text = format(
      "stop from '%s' stamped %+.1f s: %s%s, idle %s", who.c_str(), static_cast<double>(offset_ns) * 1e-9,
      sent.ack ? (sent.ack->ack_result == ACCEPTED ? "accepted" : "REJECTED") : "no acknowledgement",
      sent.ack ? (" (\"" + str(sent.ack->ack_reason) + "\")").c_str() : "",
      idle ? format("%.1f ms after it was written", ms).c_str() : "never");
  return o;
}

FaultResult stop_stamped(const FaultEnv& env, const std::string& dir, std::int64_t offset_ns) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const std::size_t from = op.history().size();
    CommandSender sender(rig.dds_settings(), "ildvs fault: a laptop with a wrong clock");
    const StopOutcome o = stop_into(rig, sender, offset_ns, "laptop-with-a-wrong-clock", r);
    // And the same sender's start with that stamp is still refused: only the stop skips the screening.
    const CommandSender::Sent start = sender.send(op, "start", offset_ns, "laptop-with-a-wrong-clock", 3s);
    const bool start_refused = start.ack && start.ack->ack_result == REJECTED &&
                               str(start.ack->ack_reason).find("not applied") != std::string::npos;
    watch(op, 700ms);  // the ramp to rest
    const msg::Status& after = latest(op);
    r.measured = o.text + format("; then a start with that stamp: %s; state %s",
                                 start.ack ? str(start.ack->ack_reason).c_str() : "no acknowledgement",
                                 state_name(after.state));
    r.pass = o.acted && start_refused && after.state == IDLE;
    close_window(rig, from, r);
  });
}

FaultResult stop_stamped_old(const FaultEnv& env, const std::string& dir) {
  return stop_stamped(env, dir, -5'000'000'000);
}

FaultResult stop_stamped_future(const FaultEnv& env, const std::string& dir) {
  return stop_stamped(env, dir, 5'000'000'000);
}

// A stop from someone who never commanded (not the holder of the controller), then, servoing again, one that
// names no sender at all: both act.
FaultResult stop_from_unknown_sender(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const std::size_t from = op.history().size();
    CommandSender sender(rig.dds_settings(), "ildvs fault: a bystander");
    const StopOutcome stranger = stop_into(rig, sender, 0, "bystander@another-laptop", r);
    const std::string back = recover(rig);
    const StopOutcome anonymous = stop_into(rig, sender, 0, "", r);
    watch(op, 700ms);
    const msg::Status& after = latest(op);
    r.measured = stranger.text + "; " + back + "; " + anonymous.text;
    r.pass = stranger.acted && anonymous.acted && back.find("servoing again") != std::string::npos &&
             after.state == IDLE;
    close_window(rig, from, r);
  });
}

// SIGTERM while servoing starts the stop ramp; a second SIGTERM 30 ms into it must neither cut the ramp short
// (a jump to zero) nor kill the process before the robot is at rest: it exits 0, once, at rest.
FaultResult signal_twice_during_ramp(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const std::size_t from = op.history().size();
    const pid_t pid = rig.controld().pid();
    const std::int64_t t0 = clock::realtime_ns();
    ::kill(pid, SIGTERM);
    watch(op, 30ms);
    ::kill(pid, SIGTERM);
    const auto code = rig.controld().wait(5s);
    watch(op, 100ms);  // the last statuses
    const msg::Status& last = latest(op);
    if (code) r.reaction_ms = ms_since(t0, last.stamp_ns);
    const bool at_rest = std::abs(last.twist_cmd[0]) + std::abs(last.twist_cmd[1]) +
                             std::abs(last.twist_cmd[2]) + std::abs(last.twist_cmd[3]) +
                             std::abs(last.twist_cmd[4]) + std::abs(last.twist_cmd[5]) ==
                         0.0;
    r.measured =
        format("%s; exit %s; last status %.0f ms after the first SIGTERM: %s, twist %s",
               state_path(op.history(), from).c_str(), code ? std::to_string(*code).c_str() : "none in 5 s",
               r.reaction_ms, state_name(last.state), at_rest ? "zero" : "NOT zero");
    const bool ok = code && *code == 0 && last.state == IDLE && at_rest;
    close_window(rig, from, r);
    r.alive_after = true;  // it was told to exit, and did
    r.pass = ok && r.motion.within;
  });
}

}  // namespace

std::span<const Fault> stop_faults() {
  static constexpr std::array<Fault, 4> faults{{
      {"stop_stamped_old", "commands",
       "a stop stamped 5 s in the past (a sender's clock behind, an NTP step)",
       "accepted and acted on: idle, decelerating within the limits; the acknowledgement says how old; a "
       "start "
       "with the same stamp is still refused",
       true, stop_stamped_old, 250.0},
      {"stop_stamped_future", "commands", "a stop stamped 5 s ahead", "the same", true, stop_stamped_future,
       250.0},
      {"stop_from_unknown_sender", "commands",
       "a stop from a sender that never commanded, then (servoing again) one with no sender",
       "both accepted and acted on: idle, decelerating within the limits", true, stop_from_unknown_sender,
       250.0},
      {"signal_twice_during_ramp", "controller",
       "SIGTERM while servoing, a second SIGTERM 30 ms into the ramp",
       "the ramp runs to rest within the limits; exit 0 once at rest, idle, twist zero", true,
       signal_twice_during_ramp, 1500.0},
  }};
  return faults;
}

}  // namespace ildvs::tools::fault
