// The command faults: a storm then a stop, invalid commands, the senders' clock stepped.
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <string>

#include "clock/clock.hpp"
#include "fault_groups.hpp"
#include "fault_steps.hpp"

namespace ildvs::tools::fault {
namespace {

using namespace std::chrono_literals;

// ---- commands -------------------------------------------------------------------------------------

FaultResult command_storm_then_stop(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    dds::Participant participant(rig.dds_settings(), "ildvs fault: command storm", dds::Role::operator_);
    dds::Writer<msg::Command> writer(participant);
    if (!writer.wait_for_readers(1, 5s))
      throw std::runtime_error("the command writer matched no reader in 5 s");
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    constexpr int kStorm = 2000;
    const std::uint64_t base = static_cast<std::uint64_t>(::getpid()) << 32;
    msg::Command c{};
    (void)msg::set_text(c.sender, "ildvs fault: command storm");
    for (int i = 1; i <= kStorm; ++i) {
      c.seq = static_cast<std::uint64_t>(i);
      c.request_id = base + c.seq;
      c.stamp_ns = clock::realtime_ns();
      (void)msg::set_text(c.verb,
                          "start");  // refused while servoing; applied after the stop, it would restart
      writer.write(c);
    }
    c.seq = kStorm + 1;
    c.request_id = base + c.seq;
    (void)msg::set_text(c.verb, "stop");
    op.mark();
    c.stamp_ns = clock::realtime_ns();
    writer.write(c);
    const std::uint64_t id = c.request_id;
    const auto ack = op.wait_status([id](const msg::Status& s) { return s.ack_request_id == id; }, 5s);
    const std::size_t acked_at = op.history().size();
    const msg::Status& after = latest_after(op, 500ms);
    // After the stop: which storm commands were acknowledged, and how (superseded by the stop, or not).
    std::uint64_t later = 0, superseded = 0, last_id = id;
    for (std::size_t i = acked_at; i < op.history().size(); ++i) {
      const msg::Status& s = op.history()[i].status;
      if (s.ack_request_id == last_id || s.ack_request_id <= base || s.ack_request_id > id) continue;
      last_id = s.ack_request_id;
      ++later;
      superseded += str(s.ack_reason).find("superseded by a stop") != std::string::npos;
    }
    const bool restarted = first_where(op.history(), acked_at,
                                       [](const msg::Status& s) { return s.state == SERVOING; }) != nullptr;
    if (ack) r.reaction_ms = ms_since(c.stamp_ns, ack->stamp_ns);
    r.measured = format(
        "stop %s %.1f ms after it was written, ahead of %llu queued starts (%llu of them superseded); state "
        "%s%s; %llu received, %llu over the rate limit, %llu rejected, %llu dropped (ring full)",
        ack ? (ack->ack_result == ACCEPTED ? "accepted" : "rejected") : "never acknowledged", r.reaction_ms,
        static_cast<unsigned long long>(later), static_cast<unsigned long long>(superseded),
        state_name(after.state), restarted ? ", RESTARTED after the stop" : "",
        rise(before, after, &msg::Status::commands_received),
        rise(before, after, &msg::Status::commands_rate_limited),
        rise(before, after, &msg::Status::commands_rejected),
        rise(before, after, &msg::Status::command_ring_drops));
    r.pass = ack && ack->ack_result == ACCEPTED && after.state == IDLE && !restarted && superseded == later;
    close_window(rig, from, r);
  });
}

FaultResult commands_invalid(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const std::size_t from = op.history().size();
    struct Bad {
      const char* verb;
      const char* args;
    };
    constexpr std::array<Bad, 5> bad{{{"fly", ""},
                                      {"set_scheme", "teapot"},
                                      {"set_desired", "nan 140 420 340"},
                                      {"set_desired", "1 2 3"},
                                      {"arm", "now please"}}};
    int rejected = 0;
    std::string reasons;
    for (const auto& b : bad) {
      const auto ack = op.command(b.verb, 3s, b.args);
      if (ack && ack->ack_result == REJECTED && !str(ack->ack_reason).empty()) ++rejected;
      reasons += (reasons.empty() ? "" : "; ") + std::string(b.verb) + ": " +
                 (ack ? str(ack->ack_reason) : std::string("no acknowledgement"));
    }
    watch(op, 200ms);
    const bool stayed = stayed_moving(op.history(), from);
    r.measured = format("%d of %zu rejected with a reason, %s; ", rejected, bad.size(),
                        state_path(op.history(), from).c_str()) +
                 reasons;
    r.pass = rejected == static_cast<int>(bad.size()) && stayed;
    close_window(rig, from, r);
  });
}

// A step of the wall clock between the senders and the controller (NTP stepping one side), as the stamps
// show it: the scripted writer's CLOCK_REALTIME stamps 5 s ahead, and a start stamped 5 s behind. The host's
// own clock is left alone: stepping it would disturb every other process on the machine. Stops with such
// stamps are faults of their own (stop_stamped_old, stop_stamped_future): they act.
FaultResult clock_step(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    rig.scripted().inject([](msg::Features& f, const msg::Features&) { f.stamp_ns += 5'000'000'000; }, 10);
    CommandSender sender(rig.dds_settings(), "ildvs fault: stepped clock");
    const CommandSender::Sent start =
        sender.send(op, "start", -5'000'000'000, "ildvs fault: stepped clock", 3s);
    const std::string reason = start.ack ? str(start.ack->ack_reason) : "no acknowledgement";
    const bool refused = start.ack && start.ack->ack_result == REJECTED &&
                         reason.rfind("start: command is 5", 0) == 0 &&
                         reason.find("s old (at most 2 s): not applied") != std::string::npos;
    const msg::Status& after = latest_after(op, 300ms);
    const bool stayed = stayed_moving(op.history(), from);
    r.measured = format("features stamped +5 s: %llu rejected, %s; start stamped -5 s: %s",
                        rise(before, after, &msg::Status::features_rejected),
                        state_path(op.history(), from).c_str(), reason.c_str());
    r.pass = refused && stayed && after.features_rejected == before.features_rejected;
    close_window(rig, from, r);
  });
}

}  // namespace

std::span<const Fault> command_faults() {
  static constexpr std::array<Fault, 3> faults{{
      {"command_storm_then_stop", "commands", "2000 starts as fast as DDS takes them, then stop",
       "stop acknowledged first and acted on (idle) however many starts are queued; every start queued "
       "before it rejected as superseded, none restarts the robot; overflow dropped and counted",
       true, command_storm_then_stop, 250.0},
      {"commands_invalid", "commands",
       "unknown verb, bad scheme, NaN in s*, s* of 3 numbers, arguments to arm",
       "each rejected with a reason naming it; servoing throughout", true, commands_invalid},
      {"clock_step", "host", "the senders' wall clock 5 s off: features stamped +5 s, a start stamped -5 s",
       "features unaffected (screened on the monotonic capture time); the start refused as old (only a stop "
       "acts whatever its stamp)",
       true, clock_step},
  }};
  return faults;
}

}  // namespace ildvs::tools::fault
