// The process faults: ildvs-perception killed, stopped or restarted; ildvs-controld stopped for 5 to 150 ms;
// an RT CPU hog on the control thread's CPU.
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "clock/clock.hpp"
#include "fault_groups.hpp"
#include "fault_steps.hpp"
#include "rt/rt_setup.hpp"

namespace ildvs::tools::fault {
namespace {

using namespace std::chrono_literals;

// ---- perception: the real process on the sim camera ---------------------------------------------------

FaultResult perception_signal(const FaultEnv& env, const std::string& dir, int signal, bool cont) {
  RigSpec spec = rig_in(dir);
  spec.real_perception = true;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const std::size_t from = op.history().size();
    op.mark();
    const std::int64_t t0 = clock::realtime_ns();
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
    const msg::Status& after = latest_after(op, 1000ms);
    const bool stayed = stayed_moving(op.history(), from);
    r.measured = format("%s; %llu overruns counted, robot feedback age now %.1f ms%s%s",
                        state_path(op.history(), from).c_str(), rise(before, after, &msg::Status::overruns),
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

// ---- the host: an RT CPU hog --------------------------------------------------------------------------

// SCHED_FIFO 90 (above the control thread's 80) on `cpu`, spinning 3 ms and sleeping 0.1 ms for `total`: each
// control cycle can only start in a gap, a period or more late, so the overruns come in a streak (with 0.5 ms
// gaps, a cycle now and then started on time inside one and broke the streak: 148 overruns, no fault).
std::string hog_cpu(int cpu, std::chrono::milliseconds total) {
  std::string error;
  std::thread hog([&] {
    rt::Report report;
    rt::configure_thread({.priority = 90, .cpu = cpu}, report);
    if (!report.pinned || !report.fifo) {
      error = "SCHED_FIFO 90 on CPU " + std::to_string(cpu) + " refused (needs CAP_SYS_NICE): " + report.text;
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
    const std::int64_t t0 = clock::realtime_ns();
    if (std::string e = hog_cpu(0, 400ms); !e.empty()) {
      r.skipped = e;
      return;
    }
    const auto fault = op.wait_status([](const msg::Status& s) { return s.state == FAULT; }, 3s);
    const msg::Status& after = latest_after(op, 300ms);
    if (fault) r.reaction_ms = ms_since(t0, fault->stamp_ns);
    r.measured = format("%s; %llu overruns; \"%s\"", state_path(op.history(), from).c_str(),
                        rise(before, after, &msg::Status::overruns),
                        fault ? str(fault->fault_reason).c_str() : "no fault");
    r.pass = fault && str(fault->fault_reason).find("overrun") != std::string::npos;
    close_window(rig, from, r);
  });
}

}  // namespace

std::span<const Fault> process_faults() {
  static constexpr std::array<Fault, 8> faults{{
      {"perception_sigkill", "perception", "SIGKILL to ildvs-perception",
       "hold (stale), then fault: features writer not alive, after the 500 ms lease; reset+arm+start after "
       "a restart servos",
       true, perception_sigkill},
      {"perception_sigstop", "perception", "SIGSTOP to ildvs-perception, SIGCONT after 0.5 s",
       "hold, then fault (liveliness lost) latched also after SIGCONT; reset+arm+start servos", true,
       perception_sigstop},
      {"perception_restart", "perception", "ildvs-perception stopped and started again (sequence from 1)",
       "the old writer's end is a fault (liveliness lost: the session ends); the new writer's samples are "
       "used within 1 s of its first, and reset+arm+start servos",
       true, perception_restart},
      {"controller_stall_5ms", "controller", "SIGSTOP to ildvs-controld, SIGCONT after 5 ms",
       "overrun counted, keeps servoing (stall < 100 ms watchdog), no step in the command", true,
       controller_stall_5ms},
      {"controller_stall_20ms", "controller", "the same for 20 ms", "the same", false, controller_stall_20ms},
      {"controller_stall_50ms", "controller", "the same for 50 ms", "the same", true, controller_stall_50ms},
      {"controller_stall_150ms", "controller", "the same for 150 ms",
       "fault: feedback_timeout (no sync, so no feedback, for longer than the 100 ms watchdog); decelerates "
       "within the limits",
       true, controller_stall_150ms},
      {"cpu_hog_rt", "host", "SCHED_FIFO 90 on the control thread's CPU: 3 ms spin, 0.1 ms sleep, for 0.4 s",
       "fault: overrun streak (20 consecutive cycles started a period late); decelerates within the limits",
       true, cpu_hog_rt},
  }};
  return faults;
}

}  // namespace ildvs::tools::fault
