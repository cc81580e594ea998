// `ildvs bus-check`: drives a real RobotBus (bus::make_robot_bus, which the daemon's open_controld_bus calls)
// at the control rate against a robot on the bus (ildvs-simrobot or the real arm) and reports what a
// deployment needs to know: every command answered, no frame lost, no fault, loop timing, and the command →
// feedback round trip. The loop is the daemon's in miniature: absolute-time sleeps, nothing allocated or
// printed between the first and last cycle.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "bus/bus_config.hpp"
#include "bus/clock.hpp"
#include "bus/fault_names.hpp"
#include "bus/make_robot_bus.hpp"
#include "cli/args.hpp"
#include "common/bus_options.hpp"
#include "rt/periodic_wakeup.hpp"
#include "rt/rt_setup.hpp"
#include "stats/summary.hpp"
#include "subcommands.hpp"

namespace ildvs::tools {
namespace {

double percentile_us(std::vector<std::int64_t>& v, double q) {
  return stats::quantile(v, q) / 1e3;  // NaN when empty
}

// A 2 cm circle in the horizontal plane around `start` at 0.5 Hz (6 cm/s): small, smooth, always reachable.
bus::RobotCommand circle_command(const Pose& start, std::uint64_t k, double rate_hz, double amplitude) {
  bus::RobotCommand c;
  c.sequence = k;
  c.enabled = true;
  c.target = start;
  const double phase = 2.0 * std::numbers::pi * 0.5 * static_cast<double>(k) / rate_hz;
  c.target.position += Eigen::Vector3d(amplitude * (std::cos(phase) - 1.0), amplitude * std::sin(phase), 0.0);
  return c;
}

struct CheckOptions {
  BusOptions bus;
  std::uint64_t cycles = 10000;
  double amplitude = 0.02;
  double wait_s = 5.0;
  std::string expect_fault;
  int priority = 80;
  double drain_s = 2.0;
  std::uint32_t expected_bit = 0;  // --expect-fault's bit, 0 without it
};

// nullopt to go on; else the exit code (--help, or bad arguments after saying why on stderr).
std::optional<int> parse_options(int argc, char** argv, CheckOptions& o) {
  cli::ArgParser args(
      "ildvs bus-check",
      "Drive the robot bus at the control rate against a robot (ildvs-simrobot or the arm) and "
      "report lost frames, faults, loop timing and the command-feedback round trip.");
  add_bus_options(args, o.bus);
  args.option("--cycles", o.cycles, "control cycles to run (10 s at 1 kHz by default)");
  args.option("--amplitude", o.amplitude, "radius of the commanded circle, m (0: hold the start pose)");
  args.option("--wait", o.wait_s, "seconds to wait for the robot's first feedback (and enabled drives)");
  args.option("--expect-fault", o.expect_fault,
              "succeed when this fault appears (and stop), fail if it does not: " + bus::all_fault_names());
  args.option("--drain", o.drain_s,
              "after the last cycle, wait up to this long for the remaining feedback, s");
  args.option("--priority", o.priority, "SCHED_FIFO priority for the loop when permitted (0: do not try)");
  args.epilog(
      "Exit status: 0 when every command was answered with no fault (or the expected fault appeared), 1\n"
      "otherwise, 2 for bad arguments or config. The summary is one key=value line on stdout.");
  if (auto code = args.parse(argc, argv)) return *code;
  if (!o.expect_fault.empty()) {
    const auto b = bus::fault_bit(o.expect_fault);
    if (!b) {
      std::fprintf(stderr, "ildvs bus-check: --expect-fault '%s' is not one of %s\n", o.expect_fault.c_str(),
                   bus::all_fault_names().c_str());
      return 2;
    }
    o.expected_bit = *b;
  }
  if (o.cycles == 0 || o.cycles > 100'000'000 || !(o.amplitude >= 0.0 && o.amplitude <= 0.2) ||
      !(o.wait_s > 0.0) || !(o.drain_s >= 0.0) || o.priority < 0 || o.priority > 99) {
    std::fprintf(
        stderr,
        "ildvs bus-check: --cycles must be in 1..1e8, --amplitude in [0, 0.2] m, --wait > 0, --drain >= 0,\n"
        "--priority in 0..99\n");
    return 2;
  }
  return std::nullopt;
}

// Send time of every command by its 1-based number: the robot answers SYNCs in order, so feedback set n
// answers command n, and the round trip is the feedback's kernel arrival stamp minus the command's send time.
struct SendTimes {
  static constexpr std::uint64_t kRing = 8192;
  std::vector<std::int64_t> send_ns = std::vector<std::int64_t>(kRing);
  std::uint64_t sent = 0;

  void record(std::int64_t stamp_ns) { send_ns[sent % kRing] = stamp_ns; }
  // The round trip `fb` closes, if it answers a command still in the ring.
  std::optional<std::int64_t> round_trip(const bus::RobotFeedback& fb) const {
    if (fb.sequence < 1 || fb.sequence > sent || sent - fb.sequence >= kRing) return std::nullopt;
    return fb.stamp_ns - send_ns[(fb.sequence - 1) % kRing];
  }
};

// Warm-up (not timed): hold until the robot answers and, in joint mode, every drive is enabled. False after
// saying why on stderr.
bool warm_up(bus::RobotBus& bus, const bus::BusSettings& settings, std::int64_t period, double wait_s,
             SendTimes& times, bus::RobotFeedback& fb) {
  const std::uint32_t all_drives = (1u << settings.joint.chain.dof()) - 1u;
  bus::RobotCommand hold;
  bool have = false, ready = false;
  std::int64_t t = ildvs::clock::monotonic_ns();
  const std::int64_t deadline = t + static_cast<std::int64_t>(wait_s * 1e9);
  while (!ready && t < deadline) {
    t += period;
    rt::sleep_until(t);
    have = bus.poll(fb) || have;
    ready =
        have && (settings.protocol == bus::Protocol::pose || (fb.robot_status & all_drives) == all_drives);
    if (ready) break;
    if (have) hold.target = fb.measured;
    hold.sequence = times.sent++;
    hold.stamp_ns = ildvs::clock::monotonic_ns();
    times.record(hold.stamp_ns);
    bus.send(hold);
  }
  if (!ready) {
    std::fprintf(stderr, "ildvs bus-check: %s within %.1f s (bus faults: %s)\n",
                 have ? "the drives did not reach operation enabled" : "no feedback from the robot", wait_s,
                 bus::fault_names(bus.health().faults).c_str());
    return false;
  }
  // Faults from before the robot answered (timeouts while it was starting) are cleared as an operator would.
  if (const std::uint32_t early = bus.health().faults; early != 0) {
    std::fprintf(stderr, "bus-check: faults during warm-up (%s) cleared by reset\n",
                 bus::fault_names(early).c_str());
    bus.reset();
  }
  return true;
}

struct CycleResults {
  std::vector<std::int64_t> wake_late_ns;  // one per cycle run
  std::vector<std::int64_t> round_trip_ns;
  std::uint64_t ran = 0;
  std::int64_t fault_cycle = -1;
  std::uint64_t overruns = 0;
};

// The timed loop: a circle around `start`, one command a period; nothing allocated or printed inside.
CycleResults run_cycles(bus::RobotBus& bus, const CheckOptions& o, std::int64_t period, const Pose& start,
                        SendTimes& times, bus::RobotFeedback& fb) {
  CycleResults r;
  r.wake_late_ns.resize(o.cycles);
  r.round_trip_ns.reserve(o.cycles);
  if (o.priority > 0)
    std::fprintf(stderr, "bus-check: %s\n", rt::make_process_realtime(o.priority).text.c_str());
  std::printf("bus-check: running %llu cycles at %g Hz\n", static_cast<unsigned long long>(o.cycles),
              o.bus.rate_hz);
  std::fflush(stdout);

  // A cycle more than a period late is an overrun; the missed deadlines are skipped, never run in a burst.
  rt::PeriodicWakeup wakeup(period, ildvs::clock::monotonic_ns() + period);
  for (std::uint64_t k = 0; k < o.cycles; ++k) {
    const rt::Tick tick = wakeup.wait();
    const std::int64_t woke = tick.now_ns;
    r.wake_late_ns[k] = tick.late_ns;
    if (bus.poll(fb)) {
      if (const auto trip = times.round_trip(fb)) r.round_trip_ns.push_back(*trip);
    }
    bus::RobotCommand c = circle_command(start, k, o.bus.rate_hz, o.amplitude);
    c.stamp_ns = woke;
    times.record(woke);
    bus.send(c);
    ++times.sent;
    ++r.ran;
    const std::uint32_t faults = bus.health().faults;
    if (faults != 0 && r.fault_cycle < 0) r.fault_cycle = static_cast<std::int64_t>(k);
    if (o.expected_bit != 0 && (faults & o.expected_bit)) break;
  }
  r.wake_late_ns.resize(r.ran);
  r.overruns = wakeup.overruns();
  return r;
}

// The last commands' feedback is still on its way: poll until everything is answered or `drain_s` passed.
void drain(bus::RobotBus& bus, bus::RobotFeedback& fb, std::uint64_t sent, double drain_s) {
  const std::int64_t drain_until = ildvs::clock::monotonic_ns() + static_cast<std::int64_t>(drain_s * 1e9);
  while (fb.sequence < sent && ildvs::clock::monotonic_ns() < drain_until) {
    if (!bus.poll(fb)) {
      const timespec ms{0, 1'000'000};
      nanosleep(&ms, nullptr);
    }
  }
}

// The key=value summary line on stdout; returns the exit code.
int report(const bus::BusHealth& h, CycleResults& r, std::uint64_t sent, std::uint64_t answered,
           std::uint32_t expected_bit) {
  const std::uint64_t lost = sent > answered ? sent - answered : 0;
  std::printf(
      "bus-check: cycles=%llu sent=%llu answered=%llu lost=%llu faults=%s first_fault_cycle=%lld errors=%llu "
      "frames_sent=%llu frames_received=%llu overruns=%llu wake_p50_us=%.1f wake_p99_us=%.1f "
      "wake_max_us=%.1f",
      static_cast<unsigned long long>(r.ran), static_cast<unsigned long long>(sent),
      static_cast<unsigned long long>(answered), static_cast<unsigned long long>(lost),
      bus::fault_names(h.faults).c_str(), static_cast<long long>(r.fault_cycle),
      static_cast<unsigned long long>(h.errors), static_cast<unsigned long long>(h.frames_sent),
      static_cast<unsigned long long>(h.frames_received), static_cast<unsigned long long>(r.overruns),
      percentile_us(r.wake_late_ns, 0.5), percentile_us(r.wake_late_ns, 0.99),
      percentile_us(r.wake_late_ns, 1.0));
  std::printf(" rtt_samples=%zu", r.round_trip_ns.size());
  std::printf(" rtt_p50_us=%.1f", percentile_us(r.round_trip_ns, 0.5));
  std::printf(" rtt_p99_us=%.1f", percentile_us(r.round_trip_ns, 0.99));
  std::printf(" rtt_max_us=%.1f", percentile_us(r.round_trip_ns, 1.0));
  if (h.emergency_node != 0)
    std::printf(" emcy_node=%u emcy_code=0x%04X", h.emergency_node, h.emergency_code);
  std::printf("\n");
  if (expected_bit != 0) return (h.faults & expected_bit) ? 0 : 1;
  return (h.faults == bus::bus_fault_none && lost == 0) ? 0 : 1;
}

}  // namespace

int bus_check_main(int argc, char** argv) {
  CheckOptions o;
  if (const auto code = parse_options(argc, argv, o)) return *code;
  bus::BusSettings settings;
  try {
    settings = load_bus_settings(o.bus);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs bus-check: %s\n", e.what());
    return 2;
  }
  std::fprintf(stderr, "%s", bus::describe_settings(settings).c_str());
  const auto bus = bus::make_robot_bus(settings);
  const auto period = static_cast<std::int64_t>(1e9 / o.bus.rate_hz);

  SendTimes times;
  bus::RobotFeedback fb;
  if (!warm_up(*bus, settings, period, o.wait_s, times, fb)) return 1;
  const Pose start = fb.measured;
  CycleResults cycles = run_cycles(*bus, o, period, start, times, fb);
  drain(*bus, fb, times.sent, o.drain_s);
  return report(bus->health(), cycles, times.sent, fb.sequence, o.expected_bit);
}

}  // namespace ildvs::tools
