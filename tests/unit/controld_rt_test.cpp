// The RT thread's cycle (daemon/control_loop) allocates nothing: 10⁵ cycles through every state, with
// features and commands arriving through the real triple buffer and ring, status leaving through the real
// ring, the NODE running, and reason texts being formatted. Also the shell's small pure pieces:
// the timing histogram, the supervisor's watchdog rule and the wire conversions.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "command_lanes.hpp"
#include "control/node_sigma.hpp"
#include "control_loop.hpp"
#include "control_rig.hpp"
#include "loop_stats.hpp"
#include "node_test_model.hpp"
#include "supervisor.hpp"
#include "timing_report.hpp"
#include "wire.hpp"
#include "wire/features_wire.hpp"

namespace ildvs::controld {
namespace {

CommandSlot command(command::Command c, command::Verb verb, std::uint64_t id,
                    std::string_view sender = "test operator") {
  CommandSlot s;
  s.request_id = id;
  s.valid = true;
  s.verb = verb;
  s.command = c;
  s.verb_text.append(command::to_string(verb));
  s.sender.append(sender);
  return s;
}

// A ControlLoop on the loopback robot at the rig's start pose, on the simulated clock, one 1 ms cycle at a
// time.
struct LoopbackLoop {
  static bus::LoopbackRobotConfig robot_config() {
    bus::LoopbackRobotConfig c;
    c.initial = test::start_pose();
    return c;
  }
  void cycle() {
    test::g_sim_now_ns += 1'000'000;
    loop.cycle(Tick{test::g_sim_now_ns, test::g_sim_now_ns, 0, false});
  }

  std::unique_ptr<Channels> channels = std::make_unique<Channels>();
  bus::LoopbackRobot robot{robot_config(), &test::sim_clock};
  ControlLoop loop{test::rig_config(), nullptr, robot, *channels, 1000};
};

TEST(ControlLoopAllocation, HundredThousandCyclesThroughEveryStateAllocateNothing) {
  // Everything that allocates is built first: channels, robot, NODE, loop.
  auto channels = std::make_unique<Channels>();
  bus::LoopbackRobotConfig robot_config;
  robot_config.initial = test::start_pose();
  // A bus fault 1 s in, while servoing, so the fault text with the bus fault names is built in the loop too
  // (the script's reset at 6 s clears it for good).
  robot_config.fault_after_s = 1.0;
  bus::LoopbackRobot robot(robot_config, &test::sim_clock);
  node::NodeModel model = node::testing::make_test_model(3, 64, 0.2);
  control::NodeSigma sigma(model);
  control::ControllerConfig config = test::rig_config();
  config.scheme.scheme = Scheme::ildvs;
  auto loop = std::make_unique<ControlLoop>(config, &sigma, robot, *channels, 10);
  const sim::PointScene scene = sim::square_target(0.10);
  const std::int64_t period = 1'000'000;
  std::int64_t scheduled = test::g_sim_now_ns;
  StatusSlot status;
  std::uint64_t statuses = 0;
  std::uint64_t seq = 0;
  std::uint64_t request = 0;
  std::uint64_t arrival = 0;  // the DDS thread's count, through the real lanes (stops take their own)
  unsigned states_seen = 0;   // bit per control::State
  bool bus_fault_seen = false;

  const std::uint64_t before = testing::allocation_count();
  constexpr int cycles = 100000;
  for (int k = 0; k < cycles; ++k) {
    scheduled += period;
    test::g_sim_now_ns = scheduled + (k % 997 == 0 ? 3 * period : 20'000);  // now and then a late wake-up
    const int phase = k % 10000;
    // A 10 s script, ten times: arm, start, lose the features (hold), resume, perception dies (fault), reset,
    // and a few commands that are refused.
    if (phase == 10)
      enqueue_command(*channels, command(command::Arm{}, command::Verb::arm, ++request), ++arrival);
    if (phase == 50)
      enqueue_command(*channels, command(command::Start{}, command::Verb::start, ++request), ++arrival);
    if (phase == 60)
      enqueue_command(*channels, command(command::Arm{}, command::Verb::arm, ++request), ++arrival);
    if (phase == 3000)
      enqueue_command(*channels, command(command::Start{}, command::Verb::start, ++request), ++arrival);
    if (phase == 6000)
      enqueue_command(*channels, command(command::Reset{}, command::Verb::reset, ++request), ++arrival);
    if (phase == 6100) {
      CommandSlot bad;
      bad.request_id = ++request;
      bad.verb_text.append("fly");
      bad.error.append("unknown verb 'fly'");
      enqueue_command(*channels, bad, ++arrival);
    }
    if (phase == 9000)
      enqueue_command(*channels, command(command::Stop{}, command::Verb::stop, ++request), ++arrival);
    const bool camera = phase < 2000 || (phase >= 2500 && phase < 9500);
    channels->perception_alive.store(phase < 5000 || phase >= 5500);
    if (camera && phase % 33 == 0) {
      FeatureSlot& f = channels->features.back();
      f.present = true;
      f.sample.seq = ++seq;
      f.sample.capture_mono_ns = test::g_sim_now_ns;
      f.sample.received_mono_ns = test::g_sim_now_ns;
      f.sample.image_width = 640;
      f.sample.image_height = 480;
      const auto corners = sim::observe_box(scene, config.scheme.camera, robot.measured());
      f.sample.valid = corners.has_value();
      if (corners) f.sample.filtered_corners = *corners;
      channels->features.publish();
    }
    const Tick tick{scheduled, test::g_sim_now_ns, test::g_sim_now_ns - scheduled,
                    test::g_sim_now_ns - scheduled > period};
    loop->cycle(tick);
    while (channels->status.try_pop(status)) {
      ++statuses;
      states_seen |= 1u << static_cast<unsigned>(status.control.state);
      bus_fault_seen |= (status.control.fault_bits & control::fault_bus) != 0;
    }
  }
  const std::uint64_t after = testing::allocation_count();
  EXPECT_EQ(after - before, 0u) << (testing::counts_malloc() ? "malloc and new counted"
                                                             : "operator new counted");
  // The script really went through the states (this is not a loop that idled for 10⁵ cycles).
  EXPECT_GT(statuses, static_cast<std::uint64_t>(cycles / 10));
  EXPECT_GE(loop->controller().status().transition.count, 40u);
  for (const auto st : {control::State::idle, control::State::armed, control::State::servoing,
                        control::State::hold, control::State::fault}) {
    EXPECT_TRUE(states_seen & (1u << static_cast<unsigned>(st))) << control::to_string(st);
  }
  EXPECT_TRUE(bus_fault_seen);
  EXPECT_GT(loop->overruns(), 50u);
  EXPECT_GT(loop->stats().step.total().count(), static_cast<std::uint64_t>(cycles - 1));
}

TEST(ControlLoop, EveryCommandOfACycleIsAcknowledgedInAStatusOfItsOwn) {
  LoopbackLoop rig;
  auto& channels = rig.channels;
  CommandSlot bad;
  bad.request_id = 2;
  bad.verb_text.append("fly");
  bad.error.append("unknown verb 'fly'");
  ASSERT_TRUE(channels->commands.try_push(command(command::Arm{}, command::Verb::arm, 1)));
  ASSERT_TRUE(channels->commands.try_push(bad));
  ASSERT_TRUE(channels->commands.try_push(command(command::Reset{}, command::Verb::reset, 3)));
  ASSERT_TRUE(channels->commands.try_push(command(command::Stop{}, command::Verb::stop, 4)));
  rig.cycle();

  std::vector<std::uint64_t> acked;
  std::vector<std::uint8_t> results;
  StatusSlot status;
  while (channels->status.try_pop(status)) {
    if (!acked.empty() && acked.back() == status.ack.request_id) continue;  // a later record, same ack
    acked.push_back(status.ack.request_id);
    results.push_back(status.ack.result);
  }
  EXPECT_EQ(acked, (std::vector<std::uint64_t>{1, 2, 3, 4}));
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(results[1], 2u);  // the unknown verb, rejected with the validator's reason
}

// A stop behind a full queue acts in the first cycle; what was queued before it is rejected as superseded
// (never applied after the stop), what came after it is applied as usual.
TEST(ControlLoop, AStopOvertakesAFullQueueAndSupersedesWhatCameBefore) {
  LoopbackLoop rig;
  auto& channels = rig.channels;
  auto& loop = rig.loop;
  for (int i = 0; i < 5; ++i)
    rig.cycle();  // robot feedback first: arming needs it
  std::uint64_t arrival = 0;
  ASSERT_TRUE(enqueue_command(*channels, command(command::Arm{}, command::Verb::arm, 1), ++arrival));
  rig.cycle();
  ASSERT_EQ(loop.controller().state(), control::State::armed);

  // 62 commands queued (set_scheme: accepted whenever applied), then a stop, then an arm sent after it.
  for (std::uint64_t id = 2; id <= 63; ++id)
    ASSERT_TRUE(enqueue_command(
        *channels, command(command::SetScheme{Scheme::dvs, std::nullopt}, command::Verb::set_scheme, id),
        ++arrival));
  ASSERT_TRUE(enqueue_command(*channels, command(command::Stop{}, command::Verb::stop, 64), ++arrival));
  ASSERT_TRUE(enqueue_command(*channels, command(command::Arm{}, command::Verb::arm, 65), ++arrival));
  StatusSlot status;
  while (channels->status.try_pop(status)) {
  }

  rig.cycle();
  ASSERT_TRUE(channels->status.try_pop(status));
  EXPECT_EQ(status.ack.request_id, 64u) << "the stop is the first command acknowledged";
  EXPECT_EQ(status.ack.result, 1u);
  EXPECT_EQ(status.control.state, control::State::idle);

  std::vector<std::uint64_t> superseded;
  std::uint64_t last_acked = 64;
  for (int i = 0; i < 30; ++i)
    rig.cycle();
  while (channels->status.try_pop(status)) {
    if (status.ack.request_id == last_acked) continue;
    last_acked = status.ack.request_id;
    if (status.ack.result == 2 &&
        status.ack.reason.view().find("superseded by a stop") != std::string_view::npos)
      superseded.push_back(status.ack.request_id);
  }
  EXPECT_EQ(superseded.size(), 62u);
  EXPECT_EQ(superseded.front(), 2u);
  EXPECT_EQ(superseded.back(), 63u);
  EXPECT_EQ(last_acked, 65u) << "the arm sent after the stop is applied";
  EXPECT_EQ(loop.controller().state(), control::State::armed);
  EXPECT_EQ(channels->counters.command_ring_drops.load(), 0u);
}

// The lanes themselves: a stop takes its own lane even when the ordinary ring is full; a full lane counts a
// drop like a full ring.
TEST(CommandLanes, AStopIsQueuedWhenTheRingIsFull) {
  auto channels = std::make_unique<Channels>();
  std::uint64_t arrival = 0;
  for (;;) {
    ++arrival;
    if (!enqueue_command(*channels, command(command::Reset{}, command::Verb::reset, arrival), arrival)) break;
  }
  EXPECT_EQ(channels->counters.command_ring_drops.load(), 1u);
  EXPECT_TRUE(enqueue_command(*channels, command(command::Stop{}, command::Verb::stop, 99), ++arrival));
  CommandSlot invalid_stop = command(command::Stop{}, command::Verb::stop, 100);
  invalid_stop.valid = false;  // a stop the validator refused (stale, say) is an ordinary, rejected command
  EXPECT_FALSE(enqueue_command(*channels, invalid_stop, ++arrival));
  for (int i = 0; i < 7; ++i)
    EXPECT_TRUE(enqueue_command(*channels, command(command::Stop{}, command::Verb::stop, 101), ++arrival));
  EXPECT_FALSE(enqueue_command(*channels, command(command::Stop{}, command::Verb::stop, 102), ++arrival));
  EXPECT_EQ(channels->counters.command_ring_drops.load(), 3u);
  CommandSlot out;
  ASSERT_TRUE(channels->stops.try_pop(out));
  EXPECT_EQ(out.request_id, 99u);
  EXPECT_EQ(out.arrival, 66u);
}

// One operator at a time (docs/design.md §5.5), through the real lanes and the real controller: the first
// operator whose command is accepted holds the controller; another's commands are refused naming the holder,
// its stop is taken and releases the hold, after which the other operator may arm.
TEST(ControlLoop, TakesCommandsFromOneOperatorAtATimeAndAStopFromAnyone) {
  LoopbackLoop rig;
  auto& channels = rig.channels;
  auto& loop = rig.loop;
  std::uint64_t arrival = 0;
  StatusSlot last;
  const auto send = [&](CommandSlot slot) {
    EXPECT_TRUE(enqueue_command(*channels, slot, ++arrival));
    rig.cycle();
    StatusSlot s;
    while (channels->status.try_pop(s))
      last = s;
    EXPECT_EQ(last.ack.request_id, slot.request_id);
    return last.ack.result;
  };
  for (int i = 0; i < 5; ++i) {
    rig.cycle();  // robot feedback first
  }

  EXPECT_EQ(send(command(command::Arm{}, command::Verb::arm, 1, "alice@cell")), 1u);
  EXPECT_EQ(last.command_holder.view(), "alice@cell");
  EXPECT_EQ(send(command(command::SetScheme{Scheme::dvs, std::nullopt}, command::Verb::set_scheme, 2,
                         "bob@laptop")),
            2u);
  EXPECT_NE(last.ack.reason.view().find("'alice@cell' holds the controller"), std::string_view::npos)
      << last.ack.reason.view();
  EXPECT_EQ(send(command(command::Reset{}, command::Verb::reset, 3, "")), 2u) << "no sender, no authority";
  EXPECT_EQ(loop.controller().state(), control::State::armed) << "nothing bob sent was applied";

  EXPECT_EQ(send(command(command::Stop{}, command::Verb::stop, 4, "bob@laptop")), 1u);
  EXPECT_EQ(loop.controller().state(), control::State::idle);
  EXPECT_TRUE(last.command_holder.empty()) << "the stop released alice's hold";
  EXPECT_EQ(send(command(command::Arm{}, command::Verb::arm, 5, "bob@laptop")), 1u);
  EXPECT_EQ(last.command_holder.view(), "bob@laptop");
  EXPECT_EQ(send(command(command::Start{}, command::Verb::start, 6, "alice@cell")), 2u);
  EXPECT_EQ(loop.controller().state(), control::State::armed);
  EXPECT_EQ(channels->counters.commands_rejected.load(), 3u);
}

// A stop from a sender whose clock is far off acts like any stop (docs/design.md §5.5): from the wire sample
// through validation, its lane and the controller, and its acknowledgement says how far off the stamp was.
// Any other verb with such a stamp is refused.
TEST(ControlLoop, AStopStampedFarOffStillStopsAndItsAckSaysHowFar) {
  LoopbackLoop rig;
  for (int i = 0; i < 5; ++i)
    rig.cycle();
  std::uint64_t arrival = 0;
  StatusSlot last;
  const std::int64_t now = 1'700'000'000'000'000'000;
  const auto send = [&](const char* verb, std::int64_t stamp, std::uint64_t id) {
    msg::Command c{};
    c.seq = id;
    c.request_id = id;
    c.stamp_ns = stamp;
    (void)msg::set_text(c.verb, verb);
    (void)msg::set_text(c.sender, "laptop-with-a-slow-clock");
    enqueue_command(*rig.channels, command_from_wire(c, now, {}), ++arrival);
    rig.cycle();
    StatusSlot st;
    while (rig.channels->status.try_pop(st))
      last = st;
    EXPECT_EQ(last.ack.request_id, id);
  };
  send("arm", now, 1);
  ASSERT_EQ(rig.loop.controller().state(), control::State::armed);
  send("start", now - 5'000'000'000, 2);
  EXPECT_EQ(last.ack.result, 2u) << "an old start is refused";
  send("stop", now - 5'000'000'000, 3);
  EXPECT_EQ(last.ack.result, 1u);
  EXPECT_EQ(rig.loop.controller().state(), control::State::idle);
  EXPECT_EQ(last.ack.reason.view(), "stopping: decelerating to idle (stamped 5.000 s old)");
  send("arm", now, 4);
  ASSERT_EQ(rig.loop.controller().state(), control::State::armed);
  send("stop", now + 3'000'000'000, 5);
  EXPECT_EQ(last.ack.result, 1u);
  EXPECT_EQ(rig.loop.controller().state(), control::State::idle);
  EXPECT_EQ(last.ack.reason.view(), "stopping: decelerating to idle (stamped 3.000 s in the future)");
}

// The DDS thread's rate limit: a burst passes, the rest is dropped until the bucket refills; a valid stop is
// always admitted, an invalid one is an ordinary command.
TEST(CommandLanes, TheRateLimitDropsAFloodButNeverAStop) {
  command::CommandRateLimiter limiter(command::RateLimit{20.0, 10.0});
  const CommandSlot start = command(command::Start{}, command::Verb::start, 1);
  const CommandSlot stop = command(command::Stop{}, command::Verb::stop, 2);
  CommandSlot invalid_stop = stop;
  invalid_stop.valid = false;
  std::int64_t t = 1'000'000'000;
  int admitted = 0;
  for (int i = 0; i < 100; ++i)
    admitted += admit_command(limiter, start, t);
  EXPECT_EQ(admitted, 10) << "the burst, at one instant";
  for (int i = 0; i < 100; ++i)
    EXPECT_TRUE(admit_command(limiter, stop, t));
  EXPECT_FALSE(admit_command(limiter, invalid_stop, t));
  t += 100'000'000;  // 0.1 s at 20/s: two more
  admitted = 0;
  for (int i = 0; i < 10; ++i)
    admitted += admit_command(limiter, start, t);
  EXPECT_EQ(admitted, 2);
}

// The timing report is JSON a reader can parse whatever the RT line says (quotes, a tab, a control
// character), with the cycle counts the loop ran.
TEST(TimingReport, IsValidJsonWithTheLoopsCountsWhateverTheRtLineHolds) {
  LoopbackLoop rig;
  auto& loop = rig.loop;
  for (int i = 0; i < 25; ++i) {
    rig.cycle();
  }
  rt::Report rt;
  rt.fifo = true;
  rt.text = "SCHED_FIFO \"80\"\tpinned\x01 to cpu 1";
  const std::string path =
      (std::filesystem::temp_directory_path() / ("ildvs-timing-" + std::to_string(::getpid()) + ".json"))
          .string();
  write_timing_report(path, loop, rt);
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);  // throws on invalid JSON
  std::filesystem::remove(path);
  EXPECT_EQ(j.at("rt").get<std::string>(), rt.text);
  EXPECT_TRUE(j.at("fifo").get<bool>());
  EXPECT_EQ(j.at("cycle").at("count").get<std::uint64_t>(), 25u);
  EXPECT_EQ(j.at("period").at("count").get<std::uint64_t>(), 24u);
}

TEST(LogHistogram, QuantilesWithinOnePercent) {
  LogHistogram h;
  for (int i = 1; i <= 10000; ++i)
    h.record(i * 1000);  // 1 µs .. 10 ms, uniform
  EXPECT_EQ(h.count(), 10000u);
  EXPECT_EQ(h.max(), 10'000'000);
  for (const double q : {0.5, 0.9, 0.99, 0.999}) {
    const double exact = q * 1e7;
    EXPECT_NEAR(static_cast<double>(h.quantile(q)), exact, 0.01 * exact) << q;
  }
  h.record(-5);  // clamped to 0, never a crash
  EXPECT_EQ(h.quantile(0.0), 0);
}

TEST(Supervisor, FeedsTheWatchdogOnlyWhileTheHeartbeatAdvances) {
  std::vector<std::string> sent;
  Supervisor s([&](const std::string& m) { sent.push_back(m); });
  s.ready("idle");
  EXPECT_EQ(sent.back(), "READY=1\nSTATUS=idle");
  EXPECT_FALSE(s.check(0, "idle"));  // the loop has not run yet
  EXPECT_TRUE(s.check(10, "idle"));
  EXPECT_EQ(sent.back(), "WATCHDOG=1\nSTATUS=idle");
  EXPECT_TRUE(s.check(510, "servoing"));
  EXPECT_FALSE(s.check(510, "servoing"));  // stuck: no WATCHDOG=1, systemd will restart the service
  EXPECT_TRUE(s.stalled());
  EXPECT_EQ(sent.back().find("WATCHDOG"), std::string::npos);
  EXPECT_NE(sent.back().find("stalled"), std::string::npos);
  EXPECT_TRUE(s.check(511, "servoing"));
  EXPECT_FALSE(s.stalled());
}

TEST(Wire, FeaturesAndStatusCarryWhatTheControllerUses) {
  msg::Features f{};
  f.seq = 7;
  f.capture_mono_ns = 123;
  f.valid = true;
  f.image_width = 640;
  f.image_height = 480;
  for (int i = 0; i < 8; ++i)
    f.filtered_corners[i] = 10.0 * i;
  const FeatureSample s = wire::features_from_wire(f, 456);
  EXPECT_EQ(s.seq, 7u);
  EXPECT_EQ(s.capture_mono_ns, 123);
  EXPECT_EQ(s.received_mono_ns, 456);
  EXPECT_EQ(s.filtered_corners[7], 70.0);

  StatusSlot slot;
  slot.control.state = control::State::hold;
  slot.control.transition.from = control::State::servoing;
  slot.control.transition.to = control::State::hold;
  slot.control.transition.reason = control::Reason::features_stale;
  slot.control.transition.detail.append("feature age 0.101 s > 0.100 s");
  slot.control.fault_bits = control::fault_bus;
  slot.control.measured.position = Eigen::Vector3d(0.1, 0.2, 0.3);
  slot.ack.request_id = 99;
  slot.ack.result = 2;
  slot.ack.verb.append("fly");
  slot.ack.reason.append("unknown verb 'fly'");
  slot.command_holder.append("alice@cell");
  InputCounters counters;
  counters.features_rejected = 12;
  counters.features_by_verdict[static_cast<std::size_t>(control::Verdict::second_writer)] = 3;
  counters.features_source_changes = 1;
  counters.command_ring_drops = 2;
  counters.commands_rate_limited = 4;
  msg::Status out{};
  status_to_wire(slot, counters, 5, 1000, out);
  EXPECT_EQ(out.seq, 5u);
  EXPECT_EQ(out.state, ildvs_msgs_msg_Status_Constants_STATE_HOLD);
  EXPECT_STREQ(out.state_reason, "servoing -> hold: features stale (feature age 0.101 s > 0.100 s)");
  EXPECT_EQ(out.fault_bits, ildvs_msgs_msg_Status_Constants_FAULT_BUS_ERROR);
  EXPECT_EQ(out.pose_measured[2], 0.3);
  EXPECT_EQ(out.features_rejected, 12u);
  EXPECT_EQ(out.features_second_writer, 3u);
  EXPECT_EQ(out.features_source_changes, 1u);
  EXPECT_EQ(out.command_ring_drops, 2u);
  EXPECT_EQ(out.commands_rate_limited, 4u);
  EXPECT_STREQ(out.command_holder, "alice@cell");
  EXPECT_EQ(out.ack_request_id, 99u);
  EXPECT_STREQ(out.ack_verb, "fly");
}

TEST(Wire, InvalidCommandsBecomeRejectedSlotsWithTheValidatorsReason) {
  msg::Command c{};
  c.seq = 1;
  c.request_id = 5;
  c.stamp_ns = 1'000'000'000;
  (void)msg::set_text(c.verb, "fly");
  const CommandSlot s = command_from_wire(c, 1'000'000'000, {});
  EXPECT_FALSE(s.valid);
  EXPECT_EQ(s.verb_text.view(), "fly");
  EXPECT_NE(s.error.view().find("fly"), std::string_view::npos);
  (void)msg::set_text(c.verb, "arm");
  (void)msg::set_text(c.sender, "alice@cell");
  const CommandSlot ok = command_from_wire(c, 1'000'000'000, {});
  EXPECT_TRUE(ok.valid);
  EXPECT_EQ(ok.verb, command::Verb::arm);
  EXPECT_EQ(ok.sender.view(), "alice@cell") << "the authority is decided on it";
}

}  // namespace
}  // namespace ildvs::controld
