// ildvs-controld end to end: the real daemon (loopback robot backend), the scripted perception publisher and
// this test as the operator, all over real Cyclone DDS on a domain of the test's own.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>

#include "attractor_model.hpp"
#include "controld_harness.hpp"
#include "core/so3.hpp"
#include "dds/wire_pose.hpp"
#include "node/model.hpp"

namespace ildvs::test {
namespace {

constexpr std::uint8_t IDLE = ildvs_msgs_msg_Status_Constants_STATE_IDLE;
constexpr std::uint8_t ARMED = ildvs_msgs_msg_Status_Constants_STATE_ARMED;
constexpr std::uint8_t SERVOING = ildvs_msgs_msg_Status_Constants_STATE_SERVOING;
constexpr std::uint8_t CONVERGED = ildvs_msgs_msg_Status_Constants_STATE_CONVERGED;
constexpr std::uint8_t HOLD = ildvs_msgs_msg_Status_Constants_STATE_HOLD;
constexpr std::uint8_t FAULT = ildvs_msgs_msg_Status_Constants_STATE_FAULT;
constexpr std::uint8_t ACCEPTED = ildvs_msgs_msg_Status_Constants_ACK_ACCEPTED;
constexpr std::uint8_t REJECTED = ildvs_msgs_msg_Status_Constants_ACK_REJECTED;

// The camera looks straight down (180° about x) at a 10 cm square centred at (0.5, 0, 0.1): from 0.3 m above
// it the box is the configured s* = [220, 140, 420, 340]. The robot starts 5 cm / 4 cm off, 6 cm higher,
// turned 0.2 rad.
const Eigen::Quaterniond looking_down(0.0, 1.0, 0.0, 0.0);
Pose goal_pose() {
  return {Eigen::Vector3d(0.5, 0.0, 0.4), looking_down};
}
Pose start_pose() {
  return {Eigen::Vector3d(0.55, 0.04, 0.46), from_rotation_vector(Eigen::Vector3d(0, 0, 0.2)) * looking_down};
}

std::string list(const Eigen::Vector3d& v) {
  return "[" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) + "]";
}
std::string list(const Eigen::Quaterniond& q) {
  return "[" + std::to_string(q.w()) + ", " + std::to_string(q.x()) + ", " + std::to_string(q.y()) + ", " +
         std::to_string(q.z()) + "]";
}

double twist_norm(const msg::Status& s) {
  double n = 0;
  for (double v : s.twist_cmd)
    n += v * v;
  return std::sqrt(n);
}

Eigen::Quaterniond measured_orientation(const msg::Status& s) {
  return dds::pose_from_wire(s.pose_measured).orientation;
}

// The daemon and the operator on a fresh domain, with the test's config.
class ControldRig {
 public:
  explicit ControldRig(const std::string& name, const std::function<void(ConfigFiles&)>& edit = {})
      : dir_(name), files_(dir_, test_domain_id()) {
    // The geometry above is for a camera at the flange (identity hand-eye), fx = fy = 600 at (320, 240), not
    // the shipped camera (the authors' intrinsics, the hand-eye fitted to the demonstrations).
    files_.set("camera.fx", "600.0")
        .set("camera.fy", "600.0")
        .set("camera.cx", "320.0")
        .set("camera.cy", "240.0")
        .set("camera.ee_T_cam.position_m", "[0.0, 0.0, 0.0]")
        .set("camera.ee_T_cam.quaternion_wxyz", "[1.0, 0.0, 0.0, 0.0]")
        .set("control.lambda", "1.0")
        .set("control.converge_dwell_s", "0.3")
        .set("loop.max_late_periods", "250")  // shared VMs freeze for up to 100 ms (docs/faults.md)
        .set("loop.overrun_fault_count", "1000")
        .set("rt.lock_memory", "false")  // sanitizer builds map terabytes of shadow memory
        .set("bus.loopback.initial_position_m", list(start_pose().position))
        .set("bus.loopback.initial_quaternion_wxyz", list(start_pose().orientation));
    if (edit) edit(files_);
    config_ = files_.write();
  }

  void start_daemon() {
    daemon_ = std::make_unique<ChildProcess>(controld_argv(config_));
    op_ = std::make_unique<Operator>(files_.dds_settings());
    ASSERT_TRUE(op_->wait_connected(20s)) << daemon_log();
    ASSERT_TRUE(op_->wait_for([](const msg::Status&) { return true; }, 20s)) << daemon_log();
  }
  void start_perception(const std::vector<std::string>& extra = {}) {
    perception_ = std::make_unique<ChildProcess>(perception_argv(config_, extra));
    ASSERT_TRUE(perception_->wait_for_line("publishing", 20s)) << perception_->stderr_text();
  }
  void arm_and_start() {
    const auto arm = op_->command("arm");
    ASSERT_TRUE(arm) << daemon_log();
    ASSERT_EQ(arm->ack_result, ACCEPTED) << arm->ack_reason;
    // Features flow once the publisher sees the robot's pose in status.
    ASSERT_TRUE(op_->wait_for(
        [](const msg::Status& s) { return s.feature_age_s >= 0 && s.feature_age_s < 0.1; }, 10s));
    const auto start = op_->command("start");
    ASSERT_TRUE(start);
    ASSERT_EQ(start->ack_result, ACCEPTED) << start->ack_reason;
  }

  Operator& op() { return *op_; }
  ChildProcess& daemon() { return *daemon_; }
  ChildProcess& perception() { return *perception_; }
  // A second perception process beside the first (the first stays perception()).
  std::unique_ptr<ChildProcess> start_other_perception(const std::vector<std::string>& extra) {
    auto p = std::make_unique<ChildProcess>(perception_argv(config_, extra));
    EXPECT_TRUE(p->wait_for_line("publishing", 20s)) << p->stderr_text();
    return p;
  }
  // The daemon's log so far (for failure messages).
  std::string daemon_log() {
    daemon_->wait_for_stderr("\x01", 100ms);  // pumps what is there
    return daemon_->stderr_text();
  }
  const TempDir& dir() const { return dir_; }
  // Another operator on the rig's domain, sending as `sender`.
  std::unique_ptr<Operator> other_operator(const std::string& sender) {
    auto op = std::make_unique<Operator>(files_.dds_settings(), sender);
    EXPECT_TRUE(op->wait_connected(20s));
    return op;
  }

 private:
  TempDir dir_;
  ConfigFiles files_;
  std::string config_;
  std::unique_ptr<ChildProcess> daemon_;
  std::unique_ptr<Operator> op_;
  std::unique_ptr<ChildProcess> perception_;
};

TEST(ControldProcess, StartBeforeArmIsRefusedAndUnknownVerbsAreRejected) {
  ControldRig rig("verbs");
  rig.start_daemon();
  auto s = rig.op().command("start");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->ack_result, REJECTED);
  EXPECT_STREQ(s->ack_reason, "not armed: arm first");
  EXPECT_EQ(s->state, IDLE);
  s = rig.op().command("fly", "to the moon");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->ack_result, REJECTED);
  EXPECT_STREQ(s->ack_verb, "fly");
  EXPECT_NE(std::string(s->ack_reason).find("fly"), std::string::npos) << s->ack_reason;
  s = rig.op().command("set_scheme", "ildvs");  // no model loaded
  ASSERT_TRUE(s);
  EXPECT_EQ(s->ack_result, REJECTED);
  s = rig.op().command("arm");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->ack_result, ACCEPTED);
  ASSERT_TRUE(rig.op().wait_state(ARMED, 2s));
  s = rig.op().command("start");  // armed, but no perception running
  ASSERT_TRUE(s);
  EXPECT_EQ(s->ack_result, REJECTED);
  EXPECT_STREQ(s->ack_reason, "no fresh features");
  EXPECT_GE(s->commands_rejected, 4u);
}

// docs/design.md §5.5 over real DDS: the operator who armed holds the controller; a second one is refused
// (naming the holder) until its stop, always taken, releases the hold; a flood of commands is cut at the rate
// limit, counted, and the stop after it still acts.
TEST(ControldProcess, OneOperatorAtATimeAStopFromAnyoneAndAFloodIsRateLimited) {
  // A slow refill, so what the limit admits does not depend on how fast the host runs the test.
  ControldRig rig("authority", [](ConfigFiles& f) {
    f.set("commands.rate_limit_per_s", "0.1").set("commands.burst", "5");
  });
  rig.start_daemon();
  auto s = rig.op().command("arm");
  ASSERT_TRUE(s);
  ASSERT_EQ(s->ack_result, ACCEPTED) << s->ack_reason;
  EXPECT_STREQ(s->command_holder, "integration test");

  auto other = rig.other_operator("second laptop");
  s = other->command("set_scheme", "dvs");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->ack_result, REJECTED);
  EXPECT_NE(std::string(s->ack_reason).find("'integration test' holds the controller"), std::string::npos)
      << s->ack_reason;
  EXPECT_EQ(s->state, ARMED);

  s = other->command("stop");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->ack_result, ACCEPTED) << s->ack_reason;
  ASSERT_TRUE(other->wait_state(IDLE, 2s));
  s = other->command("arm");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->ack_result, ACCEPTED) << s->ack_reason;
  EXPECT_STREQ(s->command_holder, "second laptop");

  // A flood of 30 commands. Each is written once the daemon has counted the one before: the command topic
  // keeps the last 8 samples, so a burst of writes would be thinned by DDS before the limit saw it. With 5
  // tokens at most (3 of them used above) and 0.1/s refill, at most 5 pass; the rest are dropped and counted,
  // and a stop still acts.
  std::uint64_t received = s->commands_received;
  const std::uint64_t limited_before = s->commands_rate_limited;
  for (int i = 0; i < 30; ++i) {
    other->send("set_scheme", "dvs");
    ++received;
    ASSERT_TRUE(other->wait_for([&](const msg::Status& st) { return st.commands_received >= received; }, 5s))
        << "command " << i << " of the flood never reached the daemon\n"
        << rig.daemon_log();
  }
  s = rig.op().command("stop");
  ASSERT_TRUE(s) << rig.daemon_log();
  EXPECT_EQ(s->ack_result, ACCEPTED) << s->ack_reason;
  ASSERT_TRUE(rig.op().wait_state(IDLE, 2s));
  const std::uint64_t limited = s->commands_rate_limited - limited_before;
  EXPECT_GE(limited, 25u) << "at most the burst of 5 passes";
  EXPECT_LE(limited, 30u);
  EXPECT_NE(rig.daemon_log().find("over the rate limit"), std::string::npos);
}

TEST(ControldProcess, HoldsOnlyAfterTheFeatureTimeoutAndComesToRestWhenThePublisherStops) {
  ControldRig rig("hold");
  rig.start_daemon();
  rig.start_perception({"--publish-for-s", "1.5"});  // then silent but alive: staleness, not liveliness
  rig.arm_and_start();
  ASSERT_TRUE(rig.op().wait_for(
      [](const msg::Status& s) { return s.state == SERVOING && twist_norm(s) > 0.01; }, 5s));
  const auto hold = rig.op().wait_state(HOLD, 10s);
  ASSERT_TRUE(hold) << rig.daemon_log();
  // "servoing -> hold: features stale (feature age 0.1006 s > 0.100 s)": the age at the transition.
  double age = 0.0;
  double timeout = 0.0;
  const char* detail = std::strstr(hold->state_reason, "feature age ");
  ASSERT_NE(detail, nullptr) << hold->state_reason;
  ASSERT_EQ(std::sscanf(detail, "feature age %lf s > %lf s", &age, &timeout), 2) << hold->state_reason;
  std::printf("hold after a feature age of %.4f s (timeout %.3f s)\n", age, timeout);
  EXPECT_GE(age, timeout);  // strictly greater in the controller; the text is rounded to 0.1 ms
  // How soon after the timeout the hold comes is one period plus the kernel's wake-up latency: a reaction
  // time, reported by `ildvs fault run`, not asserted here.
  const auto stopped =
      rig.op().wait_for([](const msg::Status& s) { return s.state == HOLD && twist_norm(s) == 0.0; }, 2s);
  ASSERT_TRUE(stopped);
  const double decel_s = static_cast<double>(stopped->stamp_ns - hold->stamp_ns) * 1e-9;
  // The ramp's length in wall time (limits.hold_decel_s bounds it in the daemon's cycles) is reported, not
  // asserted: a preempted daemon stretches it without doing anything wrong.
  std::printf("zero twist %.3f s after hold\n", decel_s);
  EXPECT_GT(decel_s, 0.0);
}

TEST(ControldProcess, IlDvsWithANodeModelConvergesAndReachesTheGoalOrientation) {
  TempDir model_dir("model");
  const std::string model_path = model_dir.file("attractor.node");
  node::save_model(attractor_model({220, 140, 420, 340}, goal_pose(), 6.0), model_path);
  ControldRig rig("ildvs", [&](ConfigFiles& f) {
    f.set("node.model_file", model_path).set("control.scheme", "ildvs").set("control.desired_from", "model");
    f.erase("control.desired_box_px");
    // A host freeze longer than the features timeout holds (seen at load 10); this test is about where the
    // run ends, so it resumes by itself, the imitation continuing where it paused.
    f.set("features.auto_resume", "true");
  });
  rig.start_daemon();
  rig.start_perception();
  rig.arm_and_start();
  // A deadline that ends a run that never converges, not a timing under test: the loop runs on the wall clock
  // at 1 kHz whatever the machine's load, and converges in about 6 s (the model's duration).
  const auto converged = rig.op().wait_state(CONVERGED, 60s);
  ASSERT_TRUE(converged) << rig.daemon_log();
  EXPECT_LT(converged->eta_px, 2.0);
  const double angle_deg = angle_between_deg(measured_orientation(*converged), goal_pose().orientation);
  std::printf("IL-DVS converged: eta %.2f px, %.2f deg from the goal orientation (start: 11.5 deg)\n",
              converged->eta_px, angle_deg);
  EXPECT_LT(angle_deg, 2.0);
  EXPECT_GT(converged->node_tau, 0.0);  // the NODE ran
}

TEST(ControldProcess, SigkillOfThePublisherReportsLivelinessLostAndResetClearsTheFault) {
  ControldRig rig("liveliness");
  rig.start_daemon();
  rig.start_perception();
  rig.arm_and_start();
  ASSERT_TRUE(rig.op().wait_for([](const msg::Status& s) { return s.perception_alive; }, 5s));
  rig.perception().signal(SIGKILL);
  const auto fault = rig.op().wait_state(FAULT, 5s);
  ASSERT_TRUE(fault) << rig.daemon_log();
  EXPECT_FALSE(fault->perception_alive);
  EXPECT_EQ(fault->fault_bits, ildvs_msgs_msg_Status_Constants_FAULT_PERCEPTION_LIVELINESS_LOST);
  EXPECT_NE(std::string(fault->state_reason).find("perception liveliness lost"), std::string::npos)
      << fault->state_reason;
  // Latched: arm is refused until reset.
  auto s = rig.op().command("arm");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->ack_result, REJECTED);
  s = rig.op().command("reset");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->ack_result, ACCEPTED);
  const auto idle =
      rig.op().wait_for([](const msg::Status& st) { return st.state == IDLE && st.fault_bits == 0; }, 2s);
  ASSERT_TRUE(idle);
  EXPECT_NE(std::string(idle->state_reason).find("reset command"), std::string::npos) << idle->state_reason;
}

// systemd restarts a dead perception; the new process counts from 1 again. The daemon takes its features
// once the old writer has been silent for the liveliness lease (500 ms), instead of rejecting them as
// "regressed" until the new count passes the old one (issue 13: 178 samples after 6 s, an hour after an
// hour).
TEST(ControldProcess, ARestartedPerceptionIsAcceptedWithItsOwnCount) {
  ControldRig rig("restart");
  rig.start_daemon();
  rig.start_perception({"--first-seq", "5000"});  // as if it had run for almost three minutes
  ASSERT_TRUE(rig.op().command("arm"));
  ASSERT_TRUE(rig.op().wait_for([](const msg::Status& s) { return s.last_feature_seq > 5010; }, 10s));
  rig.perception().signal(SIGKILL);
  rig.perception().wait(5s);
  auto restarted = rig.start_other_perception({});
  const auto back = rig.op().wait_for(
      [](const msg::Status& s) {
        return s.features_source_changes == 1 && s.last_feature_seq > 0 && s.last_feature_seq < 1000 &&
               s.feature_age_s >= 0 && s.feature_age_s < 0.1;
      },
      10s);
  ASSERT_TRUE(back) << rig.daemon_log();
  EXPECT_TRUE(rig.daemon().wait_for_stderr("features from a new writer", 2s)) << rig.daemon_log();
  // Its samples were refused only while the old one could still have been alive (counted as a second
  // writer's): at 30 Hz for at most the 500 ms lease after the kill, not for the 5000 samples of the old
  // count.
  EXPECT_LE(back->features_second_writer, 20u) << rig.daemon_log();
  EXPECT_LT(back->last_feature_seq, 30u) << rig.daemon_log();
}

// A second features writer beside a live perception, one that numbers its first sample 2⁶⁴−1: refused and
// counted as a second writer, never merged, and the real perception's samples keep being taken.
TEST(ControldProcess, ASecondFeaturesWriterIsRefusedAndCannotLockPerceptionOut) {
  ControldRig rig("second-writer");
  rig.start_daemon();
  rig.start_perception();
  ASSERT_TRUE(rig.op().command("arm"));
  ASSERT_TRUE(rig.op().wait_for([](const msg::Status& s) { return s.last_feature_seq > 5; }, 10s));
  auto intruder = rig.start_other_perception({"--first-seq", "18446744073709551615"});
  const auto refused =
      rig.op().wait_for([](const msg::Status& s) { return s.features_second_writer >= 10; }, 10s);
  ASSERT_TRUE(refused) << rig.daemon_log();
  const std::uint64_t seq_then = refused->last_feature_seq;
  const auto later =
      rig.op().wait_for([&](const msg::Status& s) { return s.last_feature_seq >= seq_then + 10; }, 5s);
  ASSERT_TRUE(later) << "the real perception was locked out\n" << rig.daemon_log();
  EXPECT_LT(later->last_feature_seq, 100000u);
  EXPECT_LT(later->feature_age_s, 0.1);
  EXPECT_EQ(later->features_source_changes, 0u);
  EXPECT_TRUE(rig.daemon().wait_for_stderr("from a second features writer", 2s)) << rig.daemon_log();
}

// The perception the session started with dies while another features writer lives on (a tool, a stray
// perception): DDS still counts a writer alive, but not the source. The session ends as for any lost
// perception; it never goes on with the other writer's boxes.
TEST(ControldProcess, TheSourceDyingBesideALiveSecondWriterIsLivelinessLost) {
  ControldRig rig("source-dies");
  rig.start_daemon();
  rig.start_perception();
  rig.arm_and_start();
  ASSERT_TRUE(rig.op().wait_for([](const msg::Status& s) { return s.perception_alive; }, 5s));
  auto intruder = rig.start_other_perception({});
  ASSERT_TRUE(rig.op().wait_for([](const msg::Status& s) { return s.features_second_writer >= 5; }, 10s))
      << rig.daemon_log();
  rig.perception().signal(SIGKILL);
  const auto fault = rig.op().wait_state(FAULT, 5s);
  ASSERT_TRUE(fault) << rig.daemon_log();
  EXPECT_EQ(fault->fault_bits, ildvs_msgs_msg_Status_Constants_FAULT_PERCEPTION_LIVELINESS_LOST);
  EXPECT_NE(std::string(fault->fault_reason).find("perception liveliness lost"), std::string::npos)
      << fault->fault_reason;
}

TEST(ControldProcess, NanOutOfRangeOldAndFutureFeaturesAreRejectedAndCounted) {
  ControldRig rig("reject");
  rig.start_daemon();
  rig.start_perception({"--inject", "all", "--inject-count", "3", "--inject-after-s", "1.0"});
  ASSERT_TRUE(rig.op().command("arm"));
  ASSERT_TRUE(rig.perception().wait_for_line("injected 12", 10s)) << rig.perception().stderr_text();
  const auto counted = rig.op().wait_for([](const msg::Status& s) { return s.features_rejected >= 12; }, 3s);
  ASSERT_TRUE(counted);
  rig.op().mark();
  const auto later = rig.op().wait_for(
      [&](const msg::Status& s) { return s.stamp_ns > counted->stamp_ns + 300'000'000; }, 3s);
  ASSERT_TRUE(later);
  EXPECT_EQ(later->features_rejected, 12u);  // exactly the injected ones, and the good ones were taken
  EXPECT_GT(later->features_received, 12u + 30u);
  EXPECT_LT(later->feature_age_s, 0.1);
  // Status carries the count; the log says why, once per run of one reason, and when good samples return.
  for (const char* reason :
       {"non-finite box or corners", "detector box outside the image", "too old", "stamped in the future"}) {
    EXPECT_TRUE(rig.daemon().wait_for_stderr(std::string(" on: ") + reason, 2s))
        << reason << "\n"
        << rig.daemon().stderr_text();
  }
  EXPECT_TRUE(rig.daemon().wait_for_stderr("features accepted again at sequence ", 2s))
      << rig.daemon().stderr_text();
}

TEST(ControldProcess, SigtermWhileServoingDeceleratesAndExitsZero) {
  ControldRig rig("sigterm");
  rig.start_daemon();
  rig.start_perception();
  rig.arm_and_start();
  ASSERT_TRUE(rig.op().wait_for(
      [](const msg::Status& s) { return s.state == SERVOING && twist_norm(s) > 0.01; }, 5s));
  rig.daemon().signal(SIGTERM);
  EXPECT_EQ(rig.daemon().wait(5s), 0) << rig.daemon().stderr_text();
  const std::string log = rig.daemon().stderr_text();
  EXPECT_NE(log.find("received SIGTERM"), std::string::npos) << log;
  EXPECT_NE(log.find("servoing -> idle: shutdown"), std::string::npos) << log;
  EXPECT_NE(log.find("at rest, robot disabled"), std::string::npos) << log;
  const auto& h = rig.op().history();
  ASSERT_FALSE(h.empty());
  EXPECT_EQ(h.back().state, IDLE);
  EXPECT_EQ(twist_norm(h.back()), 0.0);
}

TEST(ControldProcess, TellsSystemdReadyAndFeedsTheWatchdogWhileTheLoopRuns) {
  TempDir sock_dir("notify");
  const std::string sock_path = sock_dir.file("notify.sock");
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", sock_path.c_str());
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  timeval tv{0, 200'000};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ControldRig rig("notify");
  // The child inherits the environment: systemd's variables for it alone.
  setenv("NOTIFY_SOCKET", sock_path.c_str(), 1);
  setenv("WATCHDOG_USEC", "200000", 1);
  rig.start_daemon();
  unsetenv("NOTIFY_SOCKET");
  unsetenv("WATCHDOG_USEC");
  std::string received;
  const auto end = std::chrono::steady_clock::now() + 10s;
  int watchdogs = 0;
  while (std::chrono::steady_clock::now() < end && watchdogs < 3) {
    char buf[512];
    const ssize_t n = recv(fd, buf, sizeof buf - 1, 0);
    if (n <= 0) continue;
    buf[n] = '\0';
    received += std::string(buf) + "\n";
    watchdogs += std::string(buf).find("WATCHDOG=1") != std::string::npos ? 1 : 0;
  }
  close(fd);
  EXPECT_NE(received.find("READY=1"), std::string::npos) << received;
  EXPECT_GE(watchdogs, 3) << received;
  rig.daemon().signal(SIGINT);
  EXPECT_EQ(rig.daemon().wait(5s), 0);
}

}  // namespace
}  // namespace ildvs::test
