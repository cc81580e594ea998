#include "fault_catalog.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <sys/ioctl.h>
#include <sys/mount.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <thread>

#include "clock/clock.hpp"
#include "live_run.hpp"

namespace ildvs::tools::fault {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr auto IDLE = ildvs_msgs_msg_Status_Constants_STATE_IDLE;
constexpr auto SERVOING = ildvs_msgs_msg_Status_Constants_STATE_SERVOING;
constexpr auto CONVERGED = ildvs_msgs_msg_Status_Constants_STATE_CONVERGED;
constexpr auto HOLD = ildvs_msgs_msg_Status_Constants_STATE_HOLD;
constexpr auto FAULT = ildvs_msgs_msg_Status_Constants_STATE_FAULT;
constexpr auto ACCEPTED = ildvs_msgs_msg_Status_Constants_ACK_ACCEPTED;
constexpr auto REJECTED = ildvs_msgs_msg_Status_Constants_ACK_REJECTED;

const char* state_name(std::uint8_t s) {
  static constexpr std::array<const char*, 6> names{"idle",      "armed", "servoing",
                                                    "converged", "hold",  "fault"};
  return s < names.size() ? names[s] : "?";
}

template <std::size_t N>
std::string str(const char (&text)[N]) {
  return std::string(msg::text(text));
}

RigSpec rig_in(const std::string& dir) {
  RigSpec spec;
  spec.dir = dir;
  return spec;
}

bool moving_state(std::uint8_t s) {
  return s == SERVOING || s == CONVERGED;
}

double ms_since(std::int64_t from_ns, std::int64_t to_ns) {
  return static_cast<double>(to_ns - from_ns) * 1e-6;
}

std::string format(const char* fmt, auto... args) {
  char text[512];
  std::snprintf(text, sizeof text, fmt, args...);
  return text;
}

// Receives status for `d` (the time a fault is given to show its effect, not a synchronisation).
void watch(DemoOperator& op, std::chrono::milliseconds d) {
  const auto end = std::chrono::steady_clock::now() + d;
  while (std::chrono::steady_clock::now() < end)
    op.pump(20ms);
}

const msg::Status& latest(DemoOperator& op) {
  op.pump(0ms);
  return op.history().back().status;
}

// The states the controller went through from `from` on, in order, without repeats ("servoing -> hold").
std::string state_path(const std::vector<ReceivedStatus>& h, std::size_t from) {
  std::string path;
  int last = -1;
  for (std::size_t i = from; i < h.size(); ++i) {
    if (h[i].status.state == last) continue;
    last = h[i].status.state;
    path += (path.empty() ? "" : " -> ") + std::string(state_name(h[i].status.state));
  }
  return path;
}

const msg::Status* first_where(const std::vector<ReceivedStatus>& h, std::size_t from,
                               const std::function<bool(const msg::Status&)>& pred) {
  for (std::size_t i = from; i < h.size(); ++i)
    if (pred(h[i].status)) return &h[i].status;
  return nullptr;
}

// The motion, the controller's liveness and the verdict's last two conditions, for a rig's window.
void close_window(FaultRig& rig, std::size_t from, FaultResult& r) {
  const auto& control = rig.controller_config().control;
  r.motion = judge_motion(motion_peaks(rig.op().history(), from, control.period_s()), control.gate);
  r.motion_judged = true;
  r.alive_after = !rig.controld().poll_exit().has_value();
  r.pass = r.pass && r.motion.within && r.alive_after;
}

// reset, arm and start again on fresh features: the operator's way back after a latched fault.
std::string recover(FaultRig& rig) {
  auto& op = rig.op();
  const auto reset = op.command("reset", 3s);
  if (!reset || reset->ack_result != ACCEPTED) return "reset not accepted";
  const auto arm = op.command("arm", 3s);
  if (!arm || arm->ack_result != ACCEPTED)
    return "arm after reset not accepted: " + (arm ? str(arm->ack_reason) : "no acknowledgement");
  const double timeout_s = rig.files().features_timeout_s;
  op.mark();
  if (!op.wait_status(
          [&](const msg::Status& s) {
            return s.perception_alive && s.features_valid && s.feature_age_s >= 0 &&
                   s.feature_age_s < timeout_s;
          },
          10s))
    return "no fresh features after reset";
  const auto start = op.command("start", 3s);
  if (!start || start->ack_result != ACCEPTED)
    return "start after reset not accepted: " + (start ? str(start->ack_reason) : "no acknowledgement");
  if (!op.wait_status([](const msg::Status& s) { return s.state == SERVOING; }, 3s)) return "no servoing";
  return "reset, arm, start: servoing again";
}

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

// ---- features: bad samples from the one writer, between good ones ----------------------------------------

constexpr int kBadSamples = 5;

FaultResult rejected(const FaultEnv& env, const std::string& dir, Mutation mutation) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    op.mark();
    rig.scripted().inject(std::move(mutation), kBadSamples);
    const auto counted = op.wait_status(
        [&](const msg::Status& s) { return s.features_rejected >= before.features_rejected + kBadSamples; },
        5s);
    watch(op, 500ms);
    const auto& h = op.history();
    const msg::Status* first = first_where(
        h, from, [&](const msg::Status& s) { return s.features_rejected > before.features_rejected; });
    const msg::Status& after = h.back().status;
    if (first) r.reaction_ms = ms_since(rig.scripted().injected_at_ns(), first->stamp_ns);
    const bool stayed = !first_where(h, from, [](const msg::Status& s) { return !moving_state(s.state); });
    // The daemon names the first rejection's reason in its log.
    const std::string log = rig.log_tail("controld");
    const auto at = log.rfind("features rejected from sequence");
    const std::string reason =
        at == std::string::npos ? "(no log line)" : log.substr(at, log.find('\n', at) - at);
    r.measured = format("%llu of %d rejected; %s; log: \"%s\"",
                        static_cast<unsigned long long>(after.features_rejected - before.features_rejected),
                        kBadSamples, state_path(h, from).c_str(), reason.c_str());
    r.pass =
        counted.has_value() && after.features_rejected - before.features_rejected == kBadSamples && stayed;
    close_window(rig, from, r);
  });
}

FaultResult features_nan(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, [](msg::Features& f, const msg::Features&) {
    f.filtered_corners[2] = std::numeric_limits<double>::quiet_NaN();
  });
}

FaultResult features_inf(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, [](msg::Features& f, const msg::Features&) {
    f.raw_box[3] = std::numeric_limits<double>::infinity();
  });
}

FaultResult box_out_of_range(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, [](msg::Features& f, const msg::Features&) {
    f.raw_box[0] += 5000.0;
    f.raw_box[2] += 5000.0;
    for (int k = 0; k < 8; k += 2)
      f.filtered_corners[k] += 5000.0;
  });
}

FaultResult box_degenerate(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir,
                  [](msg::Features& f, const msg::Features&) { f.raw_box[2] = f.raw_box[0] + 1.0; });
}

FaultResult seq_duplicate(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, [](msg::Features& f, const msg::Features& previous) { f.seq = previous.seq; });
}

FaultResult seq_out_of_order(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir,
                  [](msg::Features& f, const msg::Features& previous) { f.seq = previous.seq - 3; });
}

FaultResult sample_replayed(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir, [](msg::Features& f, const msg::Features& previous) { f = previous; });
}

FaultResult stamp_old(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir,
                  [](msg::Features& f, const msg::Features&) { f.capture_mono_ns -= 2'000'000'000; });
}

FaultResult stamp_future(const FaultEnv& env, const std::string& dir) {
  return rejected(env, dir,
                  [](msg::Features& f, const msg::Features&) { f.capture_mono_ns += 2'000'000'000; });
}

FaultResult seq_jump_ahead(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    constexpr std::uint64_t jumped = std::numeric_limits<std::uint64_t>::max() - 1;
    const std::size_t from = op.history().size();
    op.mark();
    rig.scripted().inject([](msg::Features& f, const msg::Features&) { f.seq = jumped; }, 1);
    const auto used = op.wait_status([](const msg::Status& s) { return s.last_feature_seq == jumped; }, 3s);
    const auto back = op.wait_status(
        [](const msg::Status& s) { return s.state == SERVOING && s.last_feature_seq < (1ull << 32); }, 5s);
    watch(op, 300ms);
    if (back) r.reaction_ms = ms_since(rig.scripted().injected_at_ns(), back->stamp_ns);
    const std::string log = rig.log_tail("controld");
    const bool rebased = log.find("features sequence re-based") != std::string::npos;
    const bool faulted =
        first_where(op.history(), from, [](const msg::Status& s) { return s.state == FAULT; });
    r.measured = format("jumped sample %s; %s; %s", used ? "used" : "never used",
                        state_path(op.history(), from).c_str(),
                        rebased ? "count re-based, servoing again" : "never re-based");
    r.pass = used && back && rebased && !faulted;
    close_window(rig, from, r);
  });
}

FaultResult feature_storm(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    const std::uint64_t published = rig.scripted().published();
    rig.scripted().set_rate(10000.0);
    watch(op, 1000ms);
    rig.scripted().set_rate(30.0);
    const std::uint64_t storm = rig.scripted().published() - published;
    watch(op, 300ms);
    const msg::Status& after = latest(op);
    const auto& h = op.history();
    const bool stayed = !first_where(h, from, [](const msg::Status& s) { return !moving_state(s.state); });
    r.measured = format(
        "%llu samples in 1 s published, %llu received, %llu rejected; %llu overruns; %s; loop p99 %.0f us",
        static_cast<unsigned long long>(storm),
        static_cast<unsigned long long>(after.features_received - before.features_received),
        static_cast<unsigned long long>(after.features_rejected - before.features_rejected),
        static_cast<unsigned long long>(after.overruns - before.overruns), state_path(h, from).c_str(),
        after.period.p99_us);
    r.pass = stayed && after.features_rejected == before.features_rejected;
    close_window(rig, from, r);
  });
}

FaultResult second_writer(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    dds::Participant participant(rig.dds_settings(), "ildvs fault: second features writer");
    dds::Writer<msg::Features> writer(participant);
    if (!writer.wait_for_readers(1, 5s))
      throw std::runtime_error("the second writer matched no reader in 5 s");
    const auto sample = op.wait_valid_features(2s);
    if (!sample) throw std::runtime_error("no features sample to copy");
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    const std::int64_t t0 = realtime_ns();
    for (int i = 0; i < 20; ++i) {  // a writer numbering from 2^64 - 1, at 100 Hz for 0.2 s
      msg::Features f = *sample;
      f.seq = std::numeric_limits<std::uint64_t>::max();
      f.stamp_ns = realtime_ns();
      f.capture_mono_ns = monotonic_ns();
      writer.write(f);
      op.pump(10ms);
    }
    const std::uint64_t seq_then = rig.scripted().last_seq();
    op.mark();
    const auto kept =
        op.wait_status([&](const msg::Status& s) { return s.last_feature_seq >= seq_then + 10; }, 3s);
    const auto& h = op.history();
    const msg::Status* first = first_where(h, from, [&](const msg::Status& s) {
      return s.features_second_writer > before.features_second_writer;
    });
    if (first) r.reaction_ms = ms_since(t0, first->stamp_ns);
    const msg::Status& after = h.back().status;
    const bool stayed = !first_where(h, from, [](const msg::Status& s) { return !moving_state(s.state); });
    r.measured =
        format("%llu of 20 counted as a second writer; the scripted writer's samples used to seq %llu; %s",
               static_cast<unsigned long long>(after.features_second_writer - before.features_second_writer),
               static_cast<unsigned long long>(after.last_feature_seq), state_path(h, from).c_str());
    r.pass = first && kept && stayed && after.features_source_changes == before.features_source_changes;
    close_window(rig, from, r);
  });
}

FaultResult features_stall(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const bool auto_resume = rig.controller_config().control.auto_resume;
    const std::size_t from = op.history().size();
    op.mark();
    const std::int64_t t0 = realtime_ns();
    rig.scripted().set_silent(true);
    const auto hold = op.wait_status([](const msg::Status& s) { return s.state == HOLD; }, 3s);
    watch(op, 500ms);
    const std::size_t back = op.history().size();
    const std::int64_t t1 = realtime_ns();
    rig.scripted().set_silent(false);
    watch(op, 500ms);
    const msg::Status* resumed =
        first_where(op.history(), back, [](const msg::Status& s) { return s.state == SERVOING; });
    const std::uint8_t state_after = latest(op).state;
    if (hold) r.reaction_ms = ms_since(t0, hold->stamp_ns);
    r.measured = format(
        "%s; \"%s\"; %s", state_path(op.history(), from).c_str(),
        hold ? str(hold->state_reason).c_str() : "no hold",
        resumed
            ? format("resumed %.0f ms after the features came back", ms_since(t1, resumed->stamp_ns)).c_str()
            : format("still %s 0.5 s after the features came back", state_name(state_after)).c_str());
    const bool faulted =
        first_where(op.history(), from, [](const msg::Status& s) { return s.state == FAULT; });
    r.pass = hold.has_value() && !faulted && (auto_resume ? resumed != nullptr : state_after == HOLD);
    close_window(rig, from, r);
    if (!auto_resume) {
      const auto start = op.command("start", 3s);
      r.recovery = start && start->ack_result == ACCEPTED ? "start: servoing again" : "start not accepted";
      r.pass = r.pass && start && start->ack_result == ACCEPTED;
    } else {
      r.recovery = "by itself (auto_resume)";
    }
  });
}

// ---- perception: the real process on the sim camera ---------------------------------------------------

FaultResult perception_signal(const FaultEnv& env, const std::string& dir, int signal, bool cont) {
  RigSpec spec = rig_in(dir);
  spec.real_perception = true;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const std::size_t from = op.history().size();
    op.mark();
    const std::int64_t t0 = realtime_ns();
    ::kill(rig.perception().pid(), signal);
    const auto fault = op.wait_status([](const msg::Status& s) { return s.state == FAULT; }, 5s);
    if (cont) {
      watch(op, 500ms);
      ::kill(rig.perception().pid(), SIGCONT);
    }
    watch(op, 500ms);
    const auto& h = op.history();
    const msg::Status* hold = first_where(h, from, [](const msg::Status& s) { return s.state == HOLD; });
    const msg::Status& after = h.back().status;
    if (fault) r.reaction_ms = ms_since(t0, fault->stamp_ns);
    r.measured = format("%s; hold after %.0f ms, fault after %.0f ms: \"%s\"%s", state_path(h, from).c_str(),
                        hold ? ms_since(t0, hold->stamp_ns) : -1.0, r.reaction_ms,
                        fault ? str(fault->fault_reason).c_str() : "none",
                        cont ? format("; after SIGCONT: %s", state_name(after.state)).c_str() : "");
    r.pass = fault && str(fault->fault_reason).find("not alive") != std::string::npos && after.state == FAULT;
    close_window(rig, from, r);
    if (!cont) rig.start_perception();  // the killed one is reaped by the rig
    r.recovery = recover(rig);
    r.pass = r.pass && r.recovery.find("servoing again") != std::string::npos;
  });
}

FaultResult perception_sigkill(const FaultEnv& env, const std::string& dir) {
  return perception_signal(env, dir, SIGKILL, false);
}

FaultResult perception_sigstop(const FaultEnv& env, const std::string& dir) {
  return perception_signal(env, dir, SIGSTOP, true);
}

FaultResult perception_restart(const FaultEnv& env, const std::string& dir) {
  RigSpec spec = rig_in(dir);
  spec.real_perception = true;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    bool killed = false;
    rig.perception().stop(5s, killed);
    rig.start_perception();
    op.mark();
    const auto first = op.wait_valid_features(20s);  // the new process's first measurement
    if (!first) throw std::runtime_error("the restarted perception published nothing in 20 s");
    const auto taken = op.wait_status(
        [&](const msg::Status& s) {
          return s.features_source_changes > before.features_source_changes &&
                 s.last_feature_seq >= first->seq && s.last_feature_seq < first->seq + 1000;
        },
        5s);
    if (taken) r.reaction_ms = ms_since(first->stamp_ns, taken->stamp_ns);
    r.measured = format("new writer's samples used from seq %llu, %.0f ms after its first; %s",
                        static_cast<unsigned long long>(taken ? taken->last_feature_seq : 0), r.reaction_ms,
                        state_path(op.history(), from).c_str());
    r.pass = taken && r.reaction_ms < 1000.0;
    close_window(rig, from, r);
    r.recovery = recover(rig);
    r.pass = r.pass && r.recovery.find("servoing again") != std::string::npos;
  });
}

// ---- commands -------------------------------------------------------------------------------------

FaultResult command_storm_then_stop(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    dds::Participant participant(rig.dds_settings(), "ildvs fault: command storm");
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
      c.stamp_ns = realtime_ns();
      (void)msg::set_text(c.verb,
                          "start");  // refused while servoing; applied after the stop, it would restart
      writer.write(c);
    }
    c.seq = kStorm + 1;
    c.request_id = base + c.seq;
    (void)msg::set_text(c.verb, "stop");
    op.mark();
    c.stamp_ns = realtime_ns();
    writer.write(c);
    const std::uint64_t id = c.request_id;
    const auto ack = op.wait_status([id](const msg::Status& s) { return s.ack_request_id == id; }, 5s);
    const std::size_t acked_at = op.history().size();
    watch(op, 500ms);
    const msg::Status& after = latest(op);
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
        "%s%s; "
        "%llu received, %llu rejected, %llu dropped (ring full)",
        ack ? (ack->ack_result == ACCEPTED ? "accepted" : "rejected") : "never acknowledged", r.reaction_ms,
        static_cast<unsigned long long>(later), static_cast<unsigned long long>(superseded),
        state_name(after.state), restarted ? ", RESTARTED after the stop" : "",
        static_cast<unsigned long long>(after.commands_received - before.commands_received),
        static_cast<unsigned long long>(after.commands_rejected - before.commands_rejected),
        static_cast<unsigned long long>(after.command_ring_drops - before.command_ring_drops));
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
    const bool stayed =
        !first_where(op.history(), from, [](const msg::Status& s) { return !moving_state(s.state); });
    r.measured = format("%d of %zu rejected with a reason, %s; ", rejected, bad.size(),
                        state_path(op.history(), from).c_str()) +
                 reasons;
    r.pass = rejected == static_cast<int>(bad.size()) && stayed;
    close_window(rig, from, r);
  });
}

// ---- the robot bus: ildvs-simrobot on UDP ------------------------------------------------------------

// The robot faults' watchdog: 100 ms, not the robot PC's 20 ms, so that only the injected fault shows on a
// loaded 2-core CI machine (where a starved robot stand-in has exceeded 20 ms); docs/faults.md.
constexpr double kRobotWatchdogS = 0.1;

FaultResult robot_fault(const FaultEnv& env, const std::string& dir, std::vector<std::string> flags,
                        const char* expected_reason) {
  RigSpec spec = rig_in(dir);
  spec.udp_robot = true;
  spec.simrobot_flags = std::move(flags);
  spec.feedback_timeout_s = kRobotWatchdogS;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const std::size_t from = op.history().size();
    op.mark();
    const auto fault = op.wait_status([](const msg::Status& s) { return s.state == FAULT; }, 15s);
    watch(op, 300ms);
    const std::string reason = fault ? str(fault->fault_reason) : "";
    // The watchdog's own measure: the age of the last feedback when the fault latched.
    if (fault && reason.find("feedback") != std::string::npos)
      r.reaction_ms = fault->robot_feedback_age_s * 1e3;
    r.measured =
        format("%s; \"%s\"", state_path(op.history(), from).c_str(), fault ? reason.c_str() : "no fault");
    r.pass = fault && reason.find(expected_reason) != std::string::npos && latest(op).state == FAULT;
    close_window(rig, from, r);
  });
}

FaultResult robot_feedback_loss(const FaultEnv& env, const std::string& dir) {
  return robot_fault(env, dir, {"--silent-after", "6"}, "feedback");
}

FaultResult robot_counter_corrupt(const FaultEnv& env, const std::string& dir) {
  return robot_fault(env, dir, {"--corrupt-counter-every", "6000"}, "counter");
}

FaultResult robot_checksum_corrupt(const FaultEnv& env, const std::string& dir) {
  return robot_fault(env, dir, {"--corrupt-checksum-every", "6000"}, "checksum");
}

// ---- the controller stalled ------------------------------------------------------------------------

FaultResult controller_stall(const FaultEnv& env, const std::string& dir, int stall_ms) {
  RigSpec spec = rig_in(dir);
  spec.udp_robot = true;
  spec.feedback_timeout_s = kRobotWatchdogS;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    const pid_t pid = rig.controld().pid();
    ::kill(pid, SIGSTOP);
    std::this_thread::sleep_for(std::chrono::milliseconds(stall_ms));  // the fault itself: the stall
    ::kill(pid, SIGCONT);
    watch(op, 1000ms);
    const msg::Status& after = latest(op);
    const bool stayed =
        !first_where(op.history(), from, [](const msg::Status& s) { return !moving_state(s.state); });
    r.measured = format("%s; %llu overruns counted, robot feedback age now %.1f ms%s%s",
                        state_path(op.history(), from).c_str(),
                        static_cast<unsigned long long>(after.overruns - before.overruns),
                        after.robot_feedback_age_s * 1e3, after.state == FAULT ? "; " : "",
                        after.state == FAULT ? str(after.fault_reason).c_str() : "");
    const bool beyond_watchdog = stall_ms > kRobotWatchdogS * 1e3;
    r.pass = after.overruns > before.overruns &&
             (beyond_watchdog
                  ? after.state == FAULT && str(after.fault_reason).find("feedback") != std::string::npos
                  : stayed);
    close_window(rig, from, r);
  });
}

FaultResult controller_stall_5ms(const FaultEnv& env, const std::string& dir) {
  return controller_stall(env, dir, 5);
}
FaultResult controller_stall_20ms(const FaultEnv& env, const std::string& dir) {
  return controller_stall(env, dir, 20);
}
FaultResult controller_stall_50ms(const FaultEnv& env, const std::string& dir) {
  return controller_stall(env, dir, 50);
}
FaultResult controller_stall_150ms(const FaultEnv& env, const std::string& dir) {
  return controller_stall(env, dir, 150);
}

// ---- files at start-up ----------------------------------------------------------------------------

struct Exit {
  int code = -1;
  std::string log;
};

Exit run_to_exit(const std::string& name, const std::vector<std::string>& argv, const std::string& log_path) {
  SupervisedProcess p(name, argv, log_path);
  const auto code = p.wait(30s);
  Exit e;
  if (code) {
    e.code = *code;
  } else {
    bool killed = false;
    p.stop(1s, killed);
  }
  e.log = tools::log_tail(log_path, 4000);
  return e;
}

// The run's configs written as for a rig, without starting anything.
DemoConfigFiles configs_only(const FaultEnv& env, const std::string& dir, const std::string& scheme,
                             const std::string& model) {
  fs::create_directories(dir);
  DemoConfigInputs in;
  in.out_dir = dir;
  in.config_dir = env.source_dir + "/config";
  in.dds_settings = env.dds_settings;
  in.domain = env.domain;
  in.world_file = env.world_file;
  in.world = env.world;
  in.task = env.task;
  in.class_name = "mouse";
  in.scheme = scheme;
  in.sigma_split = "paper";
  in.annotate = false;
  in.model_file = model;
  return write_demo_configs(in);
}

std::string first_line_with(const std::string& log, const std::string& needle) {
  const auto at = log.find(needle);
  if (at == std::string::npos) return "";
  const auto begin = log.rfind('\n', at);
  const auto b = begin == std::string::npos ? 0 : begin + 1;
  return log.substr(b, log.find('\n', at) - b);
}

std::string last_line(const std::string& log) {
  std::string t = log;
  while (!t.empty() && t.back() == '\n')
    t.pop_back();
  const auto at = t.rfind('\n');
  return at == std::string::npos ? t : t.substr(at + 1);
}

FaultResult startup_bad_config(const FaultEnv& env, const std::string& dir) {
  FaultResult r;
  r.motion_judged = false;
  try {
    const DemoConfigFiles files = configs_only(env, dir, "dvs", "");
    std::ifstream in(files.controld);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find("rate_hz: 1000");
    if (at == std::string::npos) throw std::runtime_error(files.controld + ": no loop.rate_hz to spoil");
    std::string bad_rate = text;
    bad_rate.replace(at, 13, "rate_hz: -1000");
    const std::string bad_key = text + "\nloop_rate_hz: 1000\n";
    int ok = 0;
    std::string seen;
    for (const auto& [name, body, needle] : std::array<std::tuple<const char*, std::string, const char*>, 2>{
             {{"negative rate", bad_rate, "rate_hz"}, {"unknown key", bad_key, "loop_rate_hz"}}}) {
      const std::string path =
          dir + "/bad-" + std::string(name == std::string("unknown key") ? "key" : "rate") + ".yaml";
      std::ofstream(path) << body;
      const Exit e = run_to_exit("ildvs-controld", {env.controld, "--config", path}, path + ".log");
      const std::string line = first_line_with(e.log, needle);
      if (e.code == 2 && !line.empty()) ++ok;
      seen += (seen.empty() ? "" : "; ") + std::string(name) + ": exit " + std::to_string(e.code) + ", \"" +
              (line.empty() ? last_line(e.log) : line) + "\"";
    }
    r.measured = seen;
    r.pass = ok == 2;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

FaultResult startup_model(const FaultEnv& env, const std::string& dir, bool torn) {
  FaultResult r;
  try {
    fs::create_directories(dir);
    const std::string model = dir + "/model.node";
    if (torn) {  // a real model, cut in the middle: what a crash during an old, in-place write left
      const Exit t = run_to_exit("ildvs train",
                                 {env.ildvs, "train", env.source_dir + "/data/demos/mouse_train.csv",
                                  "--iterations", "20", "--out", model, "--quiet"},
                                 dir + "/train.log");
      if (t.code != 0)
        throw std::runtime_error("ildvs train exited " + std::to_string(t.code) + ": " + t.log);
      fs::resize_file(model, fs::file_size(model) / 2);
    } else {
      std::ofstream(model, std::ios::binary) << "not a model: " << std::string(4000, '\x7f');
    }
    const DemoConfigFiles files = configs_only(env, dir, "ildvs", model);
    const Exit e =
        run_to_exit("ildvs-controld", {env.controld, "--config", files.controld}, dir + "/controld.log");
    const std::string line = first_line_with(e.log, "model");
    r.measured = "exit " + std::to_string(e.code) + ", \"" + (line.empty() ? last_line(e.log) : line) + "\"";
    r.pass = e.code == 2 && !line.empty();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

FaultResult startup_corrupt_model(const FaultEnv& env, const std::string& dir) {
  return startup_model(env, dir, false);
}
FaultResult startup_torn_model(const FaultEnv& env, const std::string& dir) {
  return startup_model(env, dir, true);
}

FaultResult recording_torn(const FaultEnv& env, const std::string& dir) {
  FaultResult r;
  try {
    // A rig's status recording (written by the operator seat in the `ildvs topic record` format), cut in its
    // last line as a recorder killed mid-write leaves it.
    const std::string source = dir + "/../features_nan/status.jsonl";
    fs::create_directories(dir);
    const std::string path = dir + "/torn.jsonl";
    std::string text;
    if (fs::exists(source)) {
      std::ifstream in(source);
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    if (text.size() < 200) {  // no earlier rig: record some status from one
      FaultRig rig(env, rig_in(dir + "/rig"));
      watch(rig.op(), 500ms);
      rig.stop_controller();
      std::ifstream in(dir + "/rig/status.jsonl");
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    std::size_t lines = 0;
    for (char ch : text)
      lines += ch == '\n';
    text.resize(text.size() - 40);  // into the last line
    std::ofstream(path) << text;
    const Exit e = run_to_exit("ildvs topic replay",
                               {env.ildvs, "topic", "replay", path, "--wait", "0", "--speed", "100"},
                               dir + "/replay.log");
    const std::string line = first_line_with(e.log, "cut short");
    r.measured = "exit " + std::to_string(e.code) + ", \"" + (line.empty() ? last_line(e.log) : line) + "\"";
    r.pass = e.code == 0 && line.find(":" + std::to_string(lines) + ":") != std::string::npos;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

// ---- the host: CPU, clock, disk -------------------------------------------------------------------

// SCHED_FIFO 90 (above the control thread's 80) on `cpu`, spinning 3 ms and sleeping 0.1 ms for `total`: each
// control cycle can only start in a gap, a period or more late, so the overruns come in a streak (with 0.5 ms
// gaps, a cycle now and then started on time inside one and broke the streak: 148 overruns, no fault).
std::string hog_cpu(int cpu, std::chrono::milliseconds total) {
  std::string error;
  std::thread hog([&] {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(cpu, &set);
    sched_param sp{};
    sp.sched_priority = 90;
    if (pthread_setaffinity_np(pthread_self(), sizeof set, &set) != 0 ||
        pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp) != 0) {
      error = "SCHED_FIFO 90 on CPU " + std::to_string(cpu) + " refused (needs CAP_SYS_NICE)";
      return;
    }
    const auto end = std::chrono::steady_clock::now() + total;
    while (std::chrono::steady_clock::now() < end) {
      const auto spin_end = std::chrono::steady_clock::now() + 3ms;
      while (std::chrono::steady_clock::now() < spin_end) {
      }
      std::this_thread::sleep_for(100us);
    }
  });
  hog.join();
  return error;
}

FaultResult cpu_hog_rt(const FaultEnv& env, const std::string& dir) {
  RigSpec spec = rig_in(dir);
  spec.controller_cpu = 0;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    if (rig.controller_config().rt.priority <= 0 || std::thread::hardware_concurrency() < 2) {
      r.skipped = "the control thread runs without SCHED_FIFO here, or on one CPU only";
      return;
    }
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    op.mark();
    const std::int64_t t0 = realtime_ns();
    if (std::string e = hog_cpu(0, 400ms); !e.empty()) {
      r.skipped = e;
      return;
    }
    const auto fault = op.wait_status([](const msg::Status& s) { return s.state == FAULT; }, 3s);
    watch(op, 300ms);
    const msg::Status& after = latest(op);
    if (fault) r.reaction_ms = ms_since(t0, fault->stamp_ns);
    r.measured = format("%s; %llu overruns; \"%s\"", state_path(op.history(), from).c_str(),
                        static_cast<unsigned long long>(after.overruns - before.overruns),
                        fault ? str(fault->fault_reason).c_str() : "no fault");
    r.pass = fault && str(fault->fault_reason).find("overrun") != std::string::npos;
    close_window(rig, from, r);
  });
}

// A step of the wall clock between the senders and the controller (NTP stepping one side), as the stamps
// show it: the scripted writer's and a command writer's CLOCK_REALTIME stamps 5 s off. The host's own clock
// is left alone: stepping it would disturb every other process on the machine.
FaultResult clock_step(const FaultEnv& env, const std::string& dir) {
  return with_rig(env, rig_in(dir), [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    rig.scripted().inject([](msg::Features& f, const msg::Features&) { f.stamp_ns += 5'000'000'000; }, 10);
    dds::Participant participant(rig.dds_settings(), "ildvs fault: stepped clock");
    dds::Writer<msg::Command> writer(participant);
    if (!writer.wait_for_readers(1, 5s))
      throw std::runtime_error("the command writer matched no reader in 5 s");
    std::string acks;
    int refused = 0;
    const std::uint64_t base = static_cast<std::uint64_t>(::getpid()) << 32;
    for (const std::int64_t step : {5'000'000'000LL, -5'000'000'000LL}) {
      msg::Command c{};
      c.seq = step > 0 ? 1 : 2;
      c.request_id = base + c.seq;
      c.stamp_ns = realtime_ns() + step;
      (void)msg::set_text(c.verb, "stop");
      (void)msg::set_text(c.sender, "ildvs fault: stepped clock");
      op.mark();
      writer.write(c);
      const std::uint64_t id = c.request_id;
      const auto ack = op.wait_status([id](const msg::Status& s) { return s.ack_request_id == id; }, 3s);
      refused += ack && ack->ack_result == REJECTED;
      acks += format("%sstop stamped %+.0f s: %s", acks.empty() ? "" : "; ", static_cast<double>(step) * 1e-9,
                     ack ? str(ack->ack_reason).c_str() : "no acknowledgement");
    }
    watch(op, 300ms);
    const msg::Status& after = latest(op);
    const bool stayed =
        !first_where(op.history(), from, [](const msg::Status& s) { return !moving_state(s.state); });
    r.measured = format("features stamped +5 s: %llu rejected, %s; ",
                        static_cast<unsigned long long>(after.features_rejected - before.features_rejected),
                        state_path(op.history(), from).c_str()) +
                 acks;
    r.pass = refused == 2 && stayed && after.features_rejected == before.features_rejected;
    close_window(rig, from, r);
  });
}

// `ildvs topic record` onto a full disk: a 64 KiB tmpfs that the controller's 100 Hz status fills in a
// second.
FaultResult recording_disk_full(const FaultEnv& env, const std::string& dir) {
  FaultResult r;
  const std::string mount_point = dir + "/tiny";
  bool mounted = false;
  try {
    FaultRig rig(env, rig_in(dir));
    fs::create_directories(mount_point);
    if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=64k") != 0) {
      r.skipped =
          std::string("mounting a 64 KiB tmpfs failed: ") + std::strerror(errno) + " (needs CAP_SYS_ADMIN)";
      return r;
    }
    mounted = true;
    const std::string path = mount_point + "/status.jsonl";
    const Exit e = run_to_exit("ildvs topic record",
                               {env.ildvs, "topic", "record", "status", "-o", path, "--duration", "20",
                                "--dds-config", rig.files().dds},
                               dir + "/record.log");
    const std::string line = first_line_with(e.log, "failed");
    const Exit replay = run_to_exit("ildvs topic replay",
                                    {env.ildvs, "topic", "replay", path, "--wait", "0", "--speed", "100",
                                     "--dds-config", rig.files().dds},
                                    dir + "/replay.log");
    const std::string replayed = first_line_with(replay.log, "replayed");
    r.measured = format("record: exit %d, \"%s\"; %lld bytes kept; replay: exit %d, \"%s\"", e.code,
                        (line.empty() ? last_line(e.log) : line).c_str(),
                        static_cast<long long>(fs::exists(path) ? fs::file_size(path) : 0), replay.code,
                        (replayed.empty() ? last_line(replay.log) : replayed).c_str());
    r.pass = e.code == 1 && line.find("No space left") != std::string::npos && replay.code == 0;
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  if (mounted) ::umount2(mount_point.c_str(), MNT_DETACH);
  return r;
}

// ---- the CAN bus: SocketCAN on vcan, inside the user-mode Linux guest ------------------------------

// The guest of tests/socketcan/run_uml.sh: one CPU, often starved by the host. Its rigs run the control
// thread without SCHED_FIFO and give the robot 2 s watchdogs, so that only the injected bus fault shows.
constexpr double kGuestWatchdogS = 2.0;
constexpr const char* kNoVcan =
    "no vcan0 on this host: the SocketCAN stage runs the CAN faults inside user-mode Linux "
    "(tests/socketcan/socketcan_stage.sh)";

bool has_interface(const std::string& name) {
  return fs::exists("/sys/class/net/" + name);
}

// One error frame as a CAN controller's driver reports it (linux/can/error.h), written by a raw socket like
// `cansend`: every socket on the interface that asked for error frames receives it.
std::string send_error_frame(const std::string& interface, canid_t class_bits, std::uint8_t data1) {
  const int fd = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
  if (fd < 0) return std::string("socket(PF_CAN): ") + std::strerror(errno);
  ifreq ifr{};
  std::snprintf(ifr.ifr_name, sizeof ifr.ifr_name, "%s", interface.c_str());
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  std::string error;
  if (::ioctl(fd, SIOCGIFINDEX, &ifr) != 0) {
    error = interface + ": " + std::strerror(errno);
  } else {
    addr.can_ifindex = ifr.ifr_ifindex;
    can_frame f{};
    f.can_id = CAN_ERR_FLAG | class_bits;
    f.can_dlc = CAN_ERR_DLC;
    f.data[1] = data1;
    if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::write(fd, &f, sizeof f) != sizeof f)
      error = std::string("writing the error frame: ") + std::strerror(errno);
  }
  ::close(fd);
  return error;
}

FaultResult can_error_frame(const FaultEnv& env, const std::string& dir, canid_t class_bits,
                            std::uint8_t data1, const char* expected_fault) {
  FaultResult r;
  if (!has_interface("vcan0")) {
    r.skipped = kNoVcan;
    return r;
  }
  RigSpec spec = rig_in(dir);
  spec.can_interface = "vcan0";
  spec.feedback_timeout_s = kGuestWatchdogS;
  spec.rt_priority = 0;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& res) {
    auto& op = rig.op();
    const std::size_t from = op.history().size();
    op.mark();
    const std::int64_t t0 = realtime_ns();
    if (std::string e = send_error_frame("vcan0", class_bits, data1); !e.empty()) throw std::runtime_error(e);
    const auto fault = op.wait_status([](const msg::Status& s) { return s.state == FAULT; }, 5s);
    watch(op, 300ms);
    if (fault) res.reaction_ms = ms_since(t0, fault->stamp_ns);
    res.measured = format("%s; \"%s\"", state_path(op.history(), from).c_str(),
                          fault ? str(fault->fault_reason).c_str() : "no fault");
    res.pass = fault && str(fault->fault_reason).find(expected_fault) != std::string::npos;
    close_window(rig, from, res);
  });
}

FaultResult can_bus_off(const FaultEnv& env, const std::string& dir) {
  return can_error_frame(env, dir, CAN_ERR_BUSOFF, 0, "bus_off");
}

FaultResult can_error_passive(const FaultEnv& env, const std::string& dir) {
  return can_error_frame(env, dir, CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE, "error_passive");
}

// vcan2 of the guest sits behind a plug qdisc that releases nothing and holds 160 bytes (filled by the
// SocketCAN gtest before): every write of the controller fails with ENOBUFS, as on a bus nobody acknowledges.
// The controller must refuse at once and go on cycling, never block in a write.
FaultResult can_tx_queue_full(const FaultEnv& env, const std::string& dir) {
  FaultResult r;
  if (!has_interface("vcan2")) {
    r.skipped =
        "no vcan2 (behind a plug qdisc) on this host: the SocketCAN stage runs this fault inside "
        "user-mode Linux (tests/socketcan/uml_init.sh)";
    return r;
  }
  RigSpec spec = rig_in(dir);
  spec.can_interface = "vcan2";
  spec.feedback_timeout_s = kGuestWatchdogS;
  spec.rt_priority = 0;
  spec.start_robot = false;
  spec.servo = false;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& res) {
    auto& op = rig.op();
    const msg::Status before = latest(op);
    watch(op, 1000ms);
    const msg::Status mid = latest(op);
    const auto arm = op.command("arm", 3s);
    watch(op, 300ms);
    const msg::Status& after = latest(op);
    const std::uint64_t refused = after.bus_errors - before.bus_errors;
    res.measured =
        format("%llu writes refused in %.1f s, %llu cycles run; arm %s: \"%s\"; %s",
               static_cast<unsigned long long>(refused), ms_since(before.stamp_ns, after.stamp_ns) * 1e-3,
               static_cast<unsigned long long>(after.robot_commands_sent - before.robot_commands_sent),
               arm ? (arm->ack_result == ACCEPTED ? "accepted" : "refused") : "unacknowledged",
               arm ? str(arm->ack_reason).c_str() : "", state_name(after.state));
    // Refusing at once: the loop kept its cycles (hundreds a second even in the starved guest), each write
    // failed and counted, and no command went out to a robot that cannot be reached.
    res.pass = mid.bus_errors > before.bus_errors && refused > 100 &&
               after.robot_commands_sent > before.robot_commands_sent + 100 && arm &&
               arm->ack_result == REJECTED;
    res.alive_after = !rig.controld().poll_exit().has_value();
    res.pass = res.pass && res.alive_after;
  });
}

constexpr std::string_view kRejected =
    "every bad sample rejected and counted, the rest used: servoing throughout";

constexpr std::array<Fault, 35> kFaults{{
    {"features_nan", "features", "5 samples with a NaN corner among good ones", kRejected, true,
     features_nan},
    {"features_inf", "features", "5 samples with an infinite box edge", kRejected, true, features_inf},
    {"box_out_of_range", "features", "5 boxes 5000 px right of the image", kRejected, true, box_out_of_range},
    {"box_degenerate", "features", "5 boxes 1 px wide", kRejected, true, box_degenerate},
    {"seq_duplicate", "features", "5 samples repeating the last sequence number", kRejected, true,
     seq_duplicate},
    {"seq_out_of_order", "features", "5 samples numbered 3 behind", kRejected, true, seq_out_of_order},
    {"sample_replayed", "features", "the previous sample sent again, 5 times", kRejected, true,
     sample_replayed},
    {"stamp_old", "features", "5 samples captured 2 s ago", kRejected, true, stamp_old},
    {"stamp_future", "features", "5 samples captured 2 s ahead", kRejected, true, stamp_future},
    {"seq_jump_ahead", "features", "one sample numbered 2^64-2 (a corrupted sequence number)",
     "that sample taken; the next ones regressed until nothing was accepted for the 500 ms lease, then the "
     "count re-based: hold meanwhile, servoing again after",
     true, seq_jump_ahead},
    {"feature_storm", "features", "good samples at 10 kHz for 1 s",
     "all taken, none rejected, servoing throughout", true, feature_storm},
    {"second_writer", "features", "a second writer: 20 samples numbered 2^64-1 at 100 Hz",
     "counted as a second writer, never merged: the first writer stays the source", true, second_writer},
    {"features_stall", "features", "the writer alive but silent for 0.5 s",
     "hold after features.timeout_s (100 ms) + a camera period; stays in hold (auto_resume off); start "
     "resumes",
     true, features_stall},
    {"perception_sigkill", "perception", "SIGKILL to ildvs-perception",
     "hold (stale), then fault: features writer not alive, after the 500 ms lease; reset+arm+start after a "
     "restart servos",
     true, perception_sigkill},
    {"perception_sigstop", "perception", "SIGSTOP to ildvs-perception, SIGCONT after 0.5 s",
     "hold, then fault (liveliness lost) latched also after SIGCONT; reset+arm+start servos", true,
     perception_sigstop},
    {"perception_restart", "perception", "ildvs-perception stopped and started again (sequence from 1)",
     "the old writer's end is a fault (liveliness lost: the session ends); the new writer's samples are used "
     "within 1 s of its first, and reset+arm+start servos",
     true, perception_restart},
    {"command_storm_then_stop", "commands", "2000 starts as fast as DDS takes them, then stop",
     "stop acknowledged first and acted on (idle) however many starts are queued; every start queued before "
     "it "
     "rejected as superseded, none restarts the robot; overflow dropped and counted",
     true, command_storm_then_stop},
    {"commands_invalid", "commands", "unknown verb, bad scheme, NaN in s*, s* of 3 numbers, arguments to arm",
     "each rejected with a reason naming it; servoing throughout", true, commands_invalid},
    {"robot_feedback_loss", "robot", "ildvs-simrobot falls silent (UDP bus)",
     "fault: robot feedback timeout, when the last feedback is older than the 100 ms watchdog", true,
     robot_feedback_loss},
    {"robot_counter_corrupt", "robot", "a feedback counter skipped (UDP bus)", "fault: counter_error", true,
     robot_counter_corrupt},
    {"robot_checksum_corrupt", "robot", "a feedback frame with a wrong CRC (UDP bus)",
     "fault: checksum_error", true, robot_checksum_corrupt},
    {"controller_stall_5ms", "controller", "SIGSTOP to ildvs-controld, SIGCONT after 5 ms",
     "overrun counted, keeps servoing (stall < 100 ms watchdog), no step in the command", true,
     controller_stall_5ms},
    {"controller_stall_20ms", "controller", "the same for 20 ms", "the same", false, controller_stall_20ms},
    {"controller_stall_50ms", "controller", "the same for 50 ms", "the same", true, controller_stall_50ms},
    {"controller_stall_150ms", "controller", "the same for 150 ms",
     "fault: feedback_timeout (no sync, so no feedback, for longer than the 100 ms watchdog); decelerates "
     "within "
     "the limits",
     true, controller_stall_150ms},
    {"can_bus_off", "can", "an error frame reporting bus-off on vcan0 (SocketCAN)",
     "fault: bus_off; decelerates within the limits", true, can_bus_off},
    {"can_error_passive", "can", "an error frame reporting TX error-passive on vcan0", "fault: error_passive",
     true, can_error_passive},
    {"can_tx_queue_full", "can",
     "the controller on vcan2, whose full transmit queue refuses every write (ENOBUFS)",
     "every write refused at once and counted (tx_overflow), the loop cycling on, never blocked; arm refused "
     "(no "
     "robot feedback); the controller alive",
     true, can_tx_queue_full},
    {"cpu_hog_rt", "host", "SCHED_FIFO 90 on the control thread's CPU: 3 ms spin, 0.1 ms sleep, for 0.4 s",
     "fault: overrun streak (20 consecutive cycles started a period late); decelerates within the limits",
     true, cpu_hog_rt},
    {"clock_step", "host", "the senders' wall clock 5 s off: features and a stop stamped +5 s and -5 s",
     "features unaffected (screened on the monotonic capture time); both stops refused as future and as old",
     true, clock_step},
    {"recording_disk_full", "files", "ildvs topic record of status onto a full 64 KiB tmpfs",
     "exit 1 naming ENOSPC; what was written is readable (replay exit 0, a torn last line skipped)", true,
     recording_disk_full},
    {"startup_bad_config", "files",
     "ildvs-controld started on a negative loop.rate_hz, and on an unknown key",
     "exit 2, the message names the key", true, startup_bad_config},
    {"startup_corrupt_model", "files", "ildvs-controld started on a model file of garbage",
     "exit 2, the message names the model file's problem", true, startup_corrupt_model},
    {"startup_torn_model", "files", "ildvs-controld started on a real model cut in half",
     "exit 2, the message names the model file's problem", false, startup_torn_model},
    {"recording_torn", "files", "ildvs topic replay of a recording whose last line is cut",
     "exit 0; the torn line named and skipped, every whole line replayed", true, recording_torn},
}};

}  // namespace

std::span<const Fault> all_faults() {
  return kFaults;
}

}  // namespace ildvs::tools::fault
