// ildvs-controld against ildvs-simrobot over the UDP transport of the robot bus: the daemon's own loop, not a
// driver, exchanges commands and feedback at 1 kHz with nothing lost, in both protocols. (The same exchange
// on real SocketCAN runs inside user-mode Linux: tests/socketcan/socketcan_stage.sh.)
#include <gtest/gtest.h>

#include <csignal>
#include <map>
#include <sstream>
#include <vector>

#include "bus/free_udp_ports.hpp"
#include "controld_harness.hpp"
#include "support/dds_test_domain.hpp"

namespace ildvs::test {
namespace {

// "key=value key=value ..." after `prefix` on the line that has it.
std::map<std::string, std::string> fields_after(const std::string& text, const std::string& prefix) {
  std::map<std::string, std::string> out;
  const auto at = text.find(prefix);
  if (at == std::string::npos) return out;
  std::istringstream line(text.substr(at + prefix.size(), text.find('\n', at) - at - prefix.size()));
  std::string item;
  while (line >> item) {
    const auto eq = item.find('=');
    if (eq != std::string::npos) out[item.substr(0, eq)] = item.substr(eq + 1);
  }
  return out;
}

struct Exchange {
  RunResult daemon;
  std::string robot_out, robot_err;
};

// ildvs-controld against ildvs-simrobot (with `robot_args`) on the UDP bus `bus_section` for `seconds`; both
// must exit 0.
// `bus_fields` is the bus: section without its braces and ports: each run gets two ports the kernel says are
// free, so parallel tests (and the ephemeral ports DDS binds) never share one.
void run_exchange(const std::string& name, const std::string& bus_fields, const std::string& seconds,
                  const std::vector<std::string>& robot_args, Exchange& out) {
  TempDir dir("controld-" + name);
  ConfigFiles files(dir, test_domain_id());
  const auto [controller_port, robot_port] = bus::free_loopback_udp_ports();
  files.set("bus", "{backend: udp, udp: {local_port: " + std::to_string(controller_port) +
                       ", peer_port: " + std::to_string(robot_port) + "}, " + bus_fields + "}");
  const std::string config = files.write();

  // The robot reads the daemon file's bus: section. It runs SCHED_FIFO like the daemon (when permitted): a
  // robot's controller is real-time, and a SCHED_OTHER stand-in starved for 20 ms by the other tests ctest
  // runs beside this one trips the daemon's feedback watchdog (bus.feedback_timeout_ms), which is a fault,
  // not a lost frame (seen once in CI: "faults feedback_timeout", every command received in sequence).
  std::vector<std::string> robot_argv = {ILDVS_SIMROBOT, "--config", config, "--priority", "70"};
  robot_argv.insert(robot_argv.end(), robot_args.begin(), robot_args.end());
  ChildProcess robot(robot_argv);
  ASSERT_TRUE(robot.wait_for_line("simrobot: ready", 10s)) << robot.stderr_text();
  out.daemon = run({ILDVS_CONTROLD, "--config", config, "--run-for-s", seconds}, 60s);
  robot.signal(SIGINT);
  ASSERT_EQ(robot.wait(10s), 0) << robot.stderr_text();
  ASSERT_EQ(out.daemon.exit_code, 0) << out.daemon.err;
  out.robot_out = robot.remaining_stdout();
  out.robot_err = robot.stderr_text();
}

// The exchange over 3 s must lose nothing. It counts frames, not deadlines: the feedback watchdog here is
// 250 ms, not the robot PC's 20 ms, because on a shared 2-core CI machine a SCHED_FIFO robot stand-in was
// still starved past 20 ms (seen: "faults feedback_timeout" with every command received in sequence). The
// 20 ms watchdog itself is the silent-robot test's subject.
void exchange(const std::string& name, const std::string& bus_fields) {
  Exchange x;
  ASSERT_NO_FATAL_FAILURE(
      run_exchange(name, bus_fields + ", feedback_timeout_ms: 250, heartbeat_timeout_ms: 1000", "3", {}, x));
  const RunResult& daemon = x.daemon;

  const auto stats = fields_after(x.robot_out, "simrobot: stats");
  ASSERT_FALSE(stats.empty()) << x.robot_out;
  const long commands = std::stol(stats.at("commands"));
  // Every period the daemon ran produced one command, seen in sequence by the robot... How many periods ran
  // in 3 s of wall time is the scheduler's business, not asserted here (tools/scripts/bench-controld does).
  std::printf("%ld commands in 3 s\n", commands);
  EXPECT_GT(commands, 0);
  EXPECT_EQ(stats.at("syncs"), stats.at("commands"));
  EXPECT_EQ(stats.at("command_gaps"), "0");
  EXPECT_EQ(stats.at("missing_commands"), "0");
  EXPECT_EQ(stats.at("rejected"), "0");
  EXPECT_EQ(stats.at("feedback_sets"), stats.at("commands"));
  // ... and every feedback frame arrived intact: a lost or corrupt one is a counter or checksum fault here.
  EXPECT_NE(daemon.err.find("bus udp: "), std::string::npos) << daemon.err;
  EXPECT_NE(daemon.err.find(" 0 errors, no faults"), std::string::npos)
      << daemon.err << "robot: " << x.robot_err;
}

TEST(ControldOnTheUdpBus, PoseModeClassicCanLosesNothing) {
  exchange("udp-pose", "protocol: pose");
}

TEST(ControldOnTheUdpBus, JointModeCanFdLosesNothing) {
  exchange("udp-joint", "protocol: joint, can_fd: true, data_bitrate: 5000000");
}

// The robot goes silent one second into the exchange: the daemon latches feedback_timeout (20 ms without
// feedback) then heartbeat_lost, says so in its log when each happens, and still shuts down cleanly.
TEST(ControldOnTheUdpBus, ASilentRobotLatchesFeedbackTimeoutAndTheLogSaysWhen) {
  Exchange x;
  ASSERT_NO_FATAL_FAILURE(run_exchange("udp-silent", "protocol: pose", "2", {"--silent-after", "1"}, x));
  const RunResult& daemon = x.daemon;

  const auto logged = daemon.err.find("ildvs-controld: bus fault: ");
  ASSERT_NE(logged, std::string::npos) << daemon.err;
  const std::string line = daemon.err.substr(logged, daemon.err.find('\n', logged) - logged);
  EXPECT_NE(line.find("feedback_timeout"), std::string::npos) << line;
  // Logged when it latched (about 1 s in, ~1000 cycles of a few frames), not at exit after 2 s.
  const auto sent_at = line.find(" (");
  ASSERT_NE(sent_at, std::string::npos) << line;
  const long sent = std::stol(line.substr(sent_at + 2));
  EXPECT_GT(sent, 500) << line;
  EXPECT_LT(sent, 3 * 1500) << line;
  // The heartbeat consumer's longer timeout follows with its own line; both are still latched at exit.
  EXPECT_NE(daemon.err.find("bus fault: heartbeat_lost|feedback_timeout"), std::string::npos) << daemon.err;
  EXPECT_NE(daemon.err.find("faults heartbeat_lost|feedback_timeout\n"), std::string::npos) << daemon.err;
  EXPECT_EQ(daemon.err.find("bus faults cleared"), std::string::npos) << daemon.err;
}

}  // namespace
}  // namespace ildvs::test
