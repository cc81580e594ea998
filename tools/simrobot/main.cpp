// ildvs-simrobot: a simulated arm on the robot bus, on either backend (SocketCAN or UDP) and either protocol
// (pose mode or CiA 402 joint mode), read from the same `bus:` section as the controller. It integrates the
// commands with first-order dynamics and its own limits, answers with feedback and heartbeats, and injects
// faults on request. Prints "simrobot: ready" once the transport is open and a stats line when it stops
// (SIGINT/SIGTERM or
// --duration), which the tests read.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "bus/clock.hpp"
#include "bus/make_robot_bus.hpp"
#include "cli/args.hpp"
#include "common/bus_options.hpp"
#include "config/yaml_config.hpp"
#include "robot_sim/joint_robot.hpp"
#include "robot_sim/sim_robot.hpp"
#include "rt/rt_setup.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

struct Injection {
  double silent_after_s = -1;
  double flood_after_s = -1;
  double emcy_after_s = -1;
  int emcy_joint = 1;
  std::string emcy_code = "0x2310";
  int drop_feedback_every = 0;
  int corrupt_counter_every = 0;
  int corrupt_checksum_every = 0;
};

int run(int argc, char** argv) {
  using namespace ildvs;
  cli::ArgParser args("ildvs-simrobot", "A simulated arm on the robot bus (both backends, both protocols).");
  tools::BusOptions bus_options;
  tools::add_bus_options(args, bus_options);
  double duration_s = 0.0;
  double time_constant_s = 0.01;
  int priority = 0;
  Injection inj;
  args.option("--duration", duration_s,
              "stop this many seconds after the controller's first frame (0: at SIGINT/SIGTERM)");
  args.option("--time-constant", time_constant_s, "first-order response of the arm to its targets, s");
  std::string initial_pose;
  args.option(
      "--initial-pose", initial_pose,
      "pose mode: start at x,y,z,qw,qx,qy,qz (metres, unit quaternion) instead of the Panda's ready pose");
  args.option("--priority", priority,
              "SCHED_FIFO priority when permitted, as a robot's RT controller would have (0: do not try)");
  args.option("--drop-feedback-every", inj.drop_feedback_every,
              "skip the feedback of every Nth cycle (0: never)");
  args.option("--corrupt-counter-every", inj.corrupt_counter_every,
              "pose mode: skip a feedback counter value every Nth cycle");
  args.option("--corrupt-checksum-every", inj.corrupt_checksum_every,
              "pose mode: a wrong CRC every Nth cycle");
  args.option("--silent-after", inj.silent_after_s,
              "stop sending anything after this many seconds (<0: never)");
  args.option("--flood-after", inj.flood_after_s,
              "after this many seconds, flood the bus with high-priority frames (id 0x001) (<0: never)");
  args.option("--emcy-after", inj.emcy_after_s,
              "joint mode: a drive fault with EMCY after this many seconds");
  args.option("--emcy-joint", inj.emcy_joint, "joint mode: the joint (1-based) whose drive faults");
  args.option("--emcy-code", inj.emcy_code,
              "joint mode: the EMCY error code sent (e.g. 0x2310 over-current)");
  args.epilog(
      "Times (--*-after, --duration) count from the first frame the controller sends.\n"
      "Faults injected here must become fault bits in the controller: drop/counter -> counter_error, "
      "checksum ->\n"
      "checksum_error, silent -> feedback_timeout and heartbeat_lost, emcy -> robot_emergency.");
  if (auto code = args.parse(argc, argv)) return *code;
  if (inj.drop_feedback_every < 0 || inj.corrupt_counter_every < 0 || inj.corrupt_checksum_every < 0) {
    std::fprintf(stderr, "ildvs-simrobot: the --*-every options take N >= 0\n%s", args.usage().c_str());
    return 2;
  }
  if (priority < 0 || priority > 99) {
    std::fprintf(stderr, "ildvs-simrobot: --priority must be in 0..99 (SCHED_FIFO range)\n");
    return 2;
  }
  if (!(time_constant_s > 0.0 && time_constant_s < 10.0)) {
    std::fprintf(stderr, "ildvs-simrobot: --time-constant must be in (0, 10) s\n");
    return 2;
  }
  std::uint16_t emcy_code = 0;
  try {
    const unsigned long c = std::stoul(inj.emcy_code, nullptr, 0);
    if (c == 0 || c > 0xFFFF) throw std::out_of_range("");
    emcy_code = static_cast<std::uint16_t>(c);
  } catch (const std::exception&) {
    std::fprintf(stderr,
                 "ildvs-simrobot: --emcy-code must be a 16-bit error code other than 0, e.g. 0x2310\n");
    return 2;
  }

  bus::BusSettings settings;
  try {
    settings = tools::load_bus_settings(bus_options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs-simrobot: %s\n", e.what());
    return 2;
  }
  if (settings.protocol == bus::Protocol::joint &&
      (inj.emcy_joint < 1 || inj.emcy_joint > settings.joint.chain.dof())) {
    std::fprintf(stderr, "ildvs-simrobot: --emcy-joint must be in 1..%d\n", settings.joint.chain.dof());
    return 2;
  }
  robot_sim::SimSettings sim;
  if (!initial_pose.empty()) {
    std::vector<double> v;
    std::size_t at = 0;
    try {
      while (at <= initial_pose.size()) {
        const std::size_t comma = std::min(initial_pose.find(',', at), initial_pose.size());
        std::size_t used = 0;
        const std::string field = initial_pose.substr(at, comma - at);
        v.push_back(std::stod(field, &used));
        if (used != field.size()) throw std::invalid_argument(field);
        at = comma + 1;
      }
    } catch (const std::exception&) {
      v.clear();
    }
    const Eigen::Quaterniond q =
        v.size() == 7 ? Eigen::Quaterniond(v[3], v[4], v[5], v[6]) : Eigen::Quaterniond();
    if (v.size() != 7 || !std::isfinite(q.norm()) || std::abs(q.norm() - 1.0) > 1e-3) {
      std::fprintf(
          stderr, "ildvs-simrobot: --initial-pose wants x,y,z,qw,qx,qy,qz with a unit quaternion, got '%s'\n",
          initial_pose.c_str());
      return 2;
    }
    if (settings.protocol != bus::Protocol::pose) {
      std::fprintf(stderr,
                   "ildvs-simrobot: --initial-pose needs the pose protocol (joint mode starts ready)\n");
      return 2;
    }
    sim.initial = Pose{Eigen::Vector3d(v[0], v[1], v[2]), q.normalized()};
  }
  sim.bus = settings;
  sim.cycle_s = 1.0 / bus_options.rate_hz;
  sim.dynamics.time_constant_s = time_constant_s;
  auto robot = robot_sim::make_sim_robot(sim);
  robot->faults().drop_feedback_every = static_cast<std::uint32_t>(inj.drop_feedback_every);
  robot->faults().corrupt_counter_every = static_cast<std::uint32_t>(inj.corrupt_counter_every);
  robot->faults().corrupt_checksum_every = static_cast<std::uint32_t>(inj.corrupt_checksum_every);
  auto transport = bus::make_frame_transport(settings, bus::Role::robot);

  if (priority > 0) std::fprintf(stderr, "simrobot: %s\n", rt::make_process_realtime(priority).text.c_str());
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::printf("simrobot: ready (%s)\n", bus::describe_configuration(settings).c_str());
  std::fflush(stdout);

  // Injection times count from the first frame the controller sends, not from this process's start.
  std::int64_t start = -1;
  std::int64_t now = 0;  // one clock read per loop (syscalls are dear inside user-mode Linux)
  auto after = [&](double s) {
    return s >= 0 && start >= 0 && now - start >= static_cast<std::int64_t>(s * 1e9);
  };
  std::vector<bus::CanFrame> out;
  out.reserve(256);
  std::uint64_t tx_failures = 0, flood_frames = 0;
  bool emcy_sent = false;
  bus::CanFrame f;
  while (!g_stop && !(duration_s > 0 && after(duration_s))) {
    if (transport->wait_readable(1)) {
      for (int i = 0; i < 1024; ++i) {
        const auto r = transport->receive(f);
        if (r != bus::RxResult::frame) break;
        if (start < 0) start = f.stamp_ns;
        robot->on_frame(f, out);
      }
    }
    now = ildvs::clock::monotonic_ns();
    robot->tick(now, out);
    if (after(inj.silent_after_s)) robot->faults().silent = true;
    if (!emcy_sent && settings.protocol == bus::Protocol::joint && after(inj.emcy_after_s)) {
      static_cast<robot_sim::JointRobot&>(*robot).inject_drive_fault(inj.emcy_joint - 1, emcy_code, out);
      emcy_sent = true;
    }
    for (const auto& frame : out) {
      if (transport->send(frame) != bus::TxResult::sent) ++tx_failures;
    }
    out.clear();
    if (after(inj.flood_after_s)) {
      bus::CanFrame spam;
      spam.id = 0x001;
      spam.len = 8;
      for (int i = 0; i < 200; ++i) {
        spam.data[0] = static_cast<std::uint8_t>(flood_frames++);
        if (transport->send(spam) != bus::TxResult::sent) ++tx_failures;
      }
    }
  }
  const auto& st = robot->stats();
  std::printf(
      "simrobot: stats syncs=%llu commands=%llu command_gaps=%llu missing_commands=%llu rejected=%llu "
      "feedback_sets=%llu heartbeats=%llu tx_failures=%llu flood_frames=%llu rx_drops=%llu\n",
      static_cast<unsigned long long>(st.syncs), static_cast<unsigned long long>(st.commands),
      static_cast<unsigned long long>(st.command_gaps), static_cast<unsigned long long>(st.missing_commands),
      static_cast<unsigned long long>(st.rejected), static_cast<unsigned long long>(st.feedback_sets),
      static_cast<unsigned long long>(st.heartbeats), static_cast<unsigned long long>(tx_failures),
      static_cast<unsigned long long>(flood_frames),
      static_cast<unsigned long long>(transport->receive_drops()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ildvs-simrobot: error: %s\n", e.what());
    return 1;
  }
}
