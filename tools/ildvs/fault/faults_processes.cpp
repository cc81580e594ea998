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
    r.pass = fault && str(fault->fault_reason) == "perception liveliness lost: features writer not alive" &&
             after.state == FAULT;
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
    r.pass = taken.has_value();  // within its bound: judge_reaction_time
    close_window(rig, from, r);
    r.recovery = recover(rig);
    r.pass = r.pass && r.recovery.find("servoing again") != std::string::npos;
  });
}

// ---- the controller stalled ------------------------------------------------------------------------

// SIGSTOP for `stall_ms` stops every thread of ildvs-controld, the control thread included: its next cycle
// starts that late. Below the run configs' timing bound (DemoConfigInputs::max_late_s, 250 ms on these rigs)
// it is an overrun, counted; above it a fault (late_cycle), whatever the robot's feedback does. On the UDP
// rig the robot answers only the controller's SYNCs, so a long stall starves its feedback too; on the
// loopback rig the robot's feedback is fresh at once after the stall, as from an arm that streams its own
// (rt_single_long_stall): only the timing watchdog can tell.
FaultResult controller_stall(const FaultEnv& env, const std::string& dir, int stall_ms, bool udp_robot) {
  RigSpec spec = rig_in(dir);
  spec.udp_robot = udp_robot;
  spec.feedback_timeout_s = kRobotWatchdogS;
  return with_rig(env, spec, [&](FaultRig& rig, FaultResult& r) {
    auto& op = rig.op();
    const msg::Status before = latest(op);
    const std::size_t from = op.history().size();
    const pid_t pid = rig.controld().pid();
    op.mark();
    const std::int64_t t0 = clock::realtime_ns();
    ::kill(pid, SIGSTOP);
    std::this_thread::sleep_for(std::chrono::milliseconds(stall_ms));  // the fault itself: the stall
    ::kill(pid, SIGCONT);
    const auto fault = op.wait_status([](const msg::Status& s) { return s.state == FAULT; }, 1s);
    const msg::Status& after = latest_after(op, fault ? 500ms : 0ms);
    const bool stayed = stayed_moving(op.history(), from);
    const double bound_ms = static_cast<double>(rig.controller_config().control.timing.max_late_ns) * 1e-6;
    if (fault) r.reaction_ms = ms_since(t0, fault->stamp_ns);
    r.measured = format("%s; %llu overruns counted, robot feedback age now %.1f ms%s%s",
                        state_path(op.history(), from).c_str(), rise(before, after, &msg::Status::overruns),
                        after.robot_feedback_age_s * 1e3, after.state == FAULT ? "; " : "",
                        after.state == FAULT ? str(after.fault_reason).c_str() : "");
    const bool beyond_bound = stall_ms > bound_ms;
    r.pass =
        after.overruns > before.overruns &&
        (beyond_bound ? fault && str(fault->fault_reason).rfind("control cycle started late: started", 0) == 0
                      : stayed);
    close_window(rig, from, r);
  });
}

FaultResult controller_stall_5ms(const FaultEnv& env, const std::string& dir) {
  return controller_stall(env, dir, 5, true);
}
FaultResult controller_stall_20ms(const FaultEnv& env, const std::string& dir) {
  return controller_stall(env, dir, 20, true);
}
FaultResult controller_stall_50ms(const FaultEnv& env, const std::string& dir) {
  return controller_stall(env, dir, 50, true);
}
FaultResult controller_stall_400ms(const FaultEnv& env, const std::string& dir) {
  return controller_stall(env, dir, 400, true);
}
FaultResult rt_single_long_stall(const FaultEnv& env, const std::string& dir) {
  return controller_stall(env, dir, 400, false);
}

// ---- the host: an RT CPU hog --------------------------------------------------------------------------

// SCHED_FIFO 90 (above the control thread's 80) on the control thread's CPU, spinning without a break for
// `spin`: the control thread, pinned to that CPU, cannot run at all meanwhile, so its next cycle starts at
// least `spin` minus one period late, by construction, however the host schedules anything else. (A hog that
// left gaps, 3 ms spin and 0.1 ms sleep, made the old "20 consecutive overruns" depend on where the gaps
// fell: 129 overruns and no fault on a fresh machine, three runs in six.)
std::string hog_cpu(int cpu, std::chrono::milliseconds spin) {
  std::string error;
  std::thread hog([&] {
    rt::Report report;
    rt::configure_thread({.priority = 90, .cpu = cpu}, report);
    if (!report.pinned || !report.fifo) {
      error = "SCHED_FIFO 90 on CPU " + std::to_string(cpu) + " refused (needs CAP_SYS_NICE): " + report.text;
      return;
    }
    const auto end = std::chrono::steady_clock::now() + spin;
    while (std::chrono::steady_clock::now() < end) {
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
    // Twice the timing bound: the fault cannot be missed, and the bound, not the spin, sets the reaction.
    const auto spin = std::chrono::milliseconds(
        std::llround(2.0 * static_cast<double>(rig.controller_config().control.timing.max_late_ns) * 1e-6));
    const std::int64_t t0 = clock::realtime_ns();
    if (std::string e = hog_cpu(0, spin); !e.empty()) {
      r.skipped = e;
      return;
    }
    const auto fault = op.wait_status([](const msg::Status& s) { return s.state == FAULT; }, 3s);
    const msg::Status& after = latest_after(op, 300ms);
    if (fault) r.reaction_ms = ms_since(t0, fault->stamp_ns);
    r.measured = format("hog %lld ms; %s; %llu overruns; \"%s\"", static_cast<long long>(spin.count()),
                        state_path(op.history(), from).c_str(), rise(before, after, &msg::Status::overruns),
                        fault ? str(fault->fault_reason).c_str() : "no fault");
    r.pass = fault && str(fault->fault_reason).rfind("control cycle started late: started", 0) == 0;
    close_window(rig, from, r);
  });
}

}  // namespace

std::span<const Fault> process_faults() {
  static constexpr std::array<Fault, 9> faults{{
      {"perception_sigkill", "perception", "SIGKILL to ildvs-perception",
       "hold (stale), then fault: features writer not alive, after the 500 ms lease; reset+arm+start after "
       "a restart servos",
       true, perception_sigkill, 1000.0},
      {"perception_sigstop", "perception", "SIGSTOP to ildvs-perception, SIGCONT after 0.5 s",
       "hold, then fault (liveliness lost) latched also after SIGCONT; reset+arm+start servos", true,
       perception_sigstop, 1000.0},
      {"perception_restart", "perception", "ildvs-perception stopped and started again (sequence from 1)",
       "the old writer's end is a fault (liveliness lost: the session ends); the new writer's samples are "
       "used within 1 s of its first, and reset+arm+start servos",
       true, perception_restart, 1000.0},
      {"controller_stall_5ms", "controller", "SIGSTOP to ildvs-controld, SIGCONT after 5 ms (UDP robot)",
       "overrun counted, keeps servoing (stall < the rigs' 250 ms timing bound), no step in the command",
       true, controller_stall_5ms},
      {"controller_stall_20ms", "controller", "the same for 20 ms", "the same", false, controller_stall_20ms},
      {"controller_stall_50ms", "controller", "the same for 50 ms", "the same", true, controller_stall_50ms},
      {"controller_stall_400ms", "controller", "the same for 400 ms",
       "fault: control cycle started late (past the rigs' 250 ms bound), named before the feedback it "
       "starved; decelerates within the limits",
       true, controller_stall_400ms, 700.0},
      {"rt_single_long_stall", "controller",
       "SIGSTOP to ildvs-controld for 400 ms on the loopback robot, whose feedback is fresh at once after",
       "fault: control cycle started late, though no other watchdog sees anything wrong; decelerates within "
       "the limits",
       true, rt_single_long_stall, 700.0},
      {"cpu_hog_rt", "host",
       "SCHED_FIFO 90 spinning on the control thread's CPU for twice the timing bound (500 ms), no gap",
       "fault: control cycle started late, by construction; decelerates within the limits", true, cpu_hog_rt,
       900.0},
  }};
  return faults;
}

}  // namespace ildvs::tools::fault
