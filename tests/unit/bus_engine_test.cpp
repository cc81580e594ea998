// Both protocol engines against the simulated robot on a FakeBus: normal exchange, and every fault the issue
// lists becoming its fault bit (corrupt/missing feedback, silence, error frames, full queues, EMCY,
// unreachable targets), cleared only by reset().
#include <gtest/gtest.h>
#include <linux/can/error.h>

#include "bus/error_frames.hpp"
#include "fake_bus.hpp"
#include "kinematics/franka_panda.hpp"
#include "robot_sim/joint_robot.hpp"
#include "support/bus_test_settings.hpp"

namespace ildvs::bus {
namespace {

using testing::Rig;

// A command that moves the end effector on a 2 cm circle around `centre` (0.13 m/s at 1 kHz).
RobotCommand circle(const Pose& centre, int k) {
  RobotCommand c;
  c.sequence = static_cast<std::uint64_t>(k);
  c.enabled = true;
  c.target = centre;
  const double t = k * 1e-3;
  c.target.position += Eigen::Vector3d(0.02 * (std::cos(6.5 * t) - 1.0), 0.02 * std::sin(6.5 * t), 0.0);
  return c;
}

class PoseBusTest : public ::testing::TestWithParam<bool> {};

TEST_P(PoseBusTest, FeedbackEveryCycleAndTheRobotFollows) {
  Rig rig(test::pose_bus_settings(GetParam()));
  const Pose start = rig.robot->pose();
  std::uint64_t last_sequence = 0;
  for (int k = 0; k < 1000; ++k) {
    ASSERT_TRUE(rig.cycle(circle(start, k))) << "cycle " << k;
    EXPECT_EQ(rig.feedback.sequence, last_sequence + 1);
    last_sequence = rig.feedback.sequence;
  }
  const BusHealth h = rig.bus->health();
  EXPECT_EQ(h.faults, bus_fault_none);
  EXPECT_EQ(h.frames_sent, 1000u * (GetParam() ? 2 : 3));  // targets + SYNC
  EXPECT_EQ(rig.robot->stats().commands, 1000u);
  EXPECT_EQ(rig.robot->stats().command_gaps, 0u);
  // First-order lag of 10 ms at 0.13 m/s: about 1.3 mm behind the target; quantisation 20 µm.
  const Pose target = circle(start, 999).target;
  EXPECT_LT((rig.feedback.measured.position - target.position).norm(), 3e-3);
  EXPECT_EQ(rig.feedback.robot_status & 0xF, 2u);  // following
}

TEST_P(PoseBusTest, DroppedFeedbackIsACounterErrorAndTheSequenceShowsTheGap) {
  Rig rig(test::pose_bus_settings(GetParam()));
  rig.robot->faults().drop_feedback_every = 50;
  const Pose start = rig.robot->pose();
  int fresh = 0;
  for (int k = 0; k < 100; ++k)
    fresh += rig.cycle(circle(start, k)) ? 1 : 0;
  EXPECT_EQ(fresh, 98);
  // The last cycle (99) was dropped too; cycle 98's feedback carries sequence 99 because the robot's counter
  // advanced through the dropped cycle 49.
  EXPECT_EQ(rig.feedback.sequence, 99u);
  EXPECT_TRUE(rig.bus->health().faults & bus_fault_counter_error);
  EXPECT_FALSE(rig.bus->health().faults & bus_fault_feedback_timeout);
}

TEST_P(PoseBusTest, CorruptCountersAndChecksumsAreFaults) {
  Rig counters(test::pose_bus_settings(GetParam()));
  counters.robot->faults().corrupt_counter_every = 30;
  Rig checksums(test::pose_bus_settings(GetParam()));
  checksums.robot->faults().corrupt_checksum_every = 30;
  const Pose start = counters.robot->pose();
  for (int k = 0; k < 29; ++k) {
    counters.cycle(circle(start, k));
    checksums.cycle(circle(start, k));
  }
  EXPECT_EQ(counters.bus->health().faults, bus_fault_none);
  EXPECT_EQ(checksums.bus->health().faults, bus_fault_none);
  for (int k = 29; k < 40; ++k) {
    counters.cycle(circle(start, k));
    checksums.cycle(circle(start, k));
  }
  EXPECT_EQ(counters.bus->health().faults, bus_fault_counter_error);
  // The corrupt frame is discarded, so that cycle's feedback is also missing from the counter sequence.
  EXPECT_EQ(checksums.bus->health().faults, bus_fault_checksum_error | bus_fault_counter_error);
}

TEST_P(PoseBusTest, SilentRobotTimesOutThenResetClearsOnlyWhenItAnswers) {
  Rig rig(test::pose_bus_settings(GetParam()));
  const Pose start = rig.robot->pose();
  for (int k = 0; k < 10; ++k)
    rig.cycle(circle(start, k));
  rig.robot->faults().silent = true;
  // The last feedback was sent at the start of cycle 9 and is polled 1 ms later; 19 silent cycles later it is
  // exactly 20 ms old: not yet a timeout.
  for (int k = 10; k < 29; ++k)
    rig.cycle(circle(start, k));
  EXPECT_EQ(rig.bus->health().faults, bus_fault_none);
  rig.cycle(circle(start, 29));
  EXPECT_EQ(rig.bus->health().faults, bus_fault_feedback_timeout);
  for (int k = 30; k < 400; ++k)
    rig.cycle(circle(start, k));
  EXPECT_EQ(rig.bus->health().faults, bus_fault_feedback_timeout | bus_fault_heartbeat_lost);
  rig.robot->faults().silent = false;
  for (int k = 400; k < 410; ++k)
    rig.cycle(circle(start, k));
  // Latched: the robot is back, but recovery is only by explicit reset.
  EXPECT_NE(rig.bus->health().faults & bus_fault_feedback_timeout, 0u);
  rig.bus->reset();
  for (int k = 410; k < 500; ++k)
    rig.cycle(circle(start, k));
  EXPECT_EQ(rig.bus->health().faults, bus_fault_none);
}

TEST_P(PoseBusTest, ABacklogAfterAStallIsNotSilence) {
  Rig rig(test::pose_bus_settings(GetParam()));
  const Pose start = rig.robot->pose();
  for (int k = 0; k < 5; ++k)
    rig.cycle(circle(start, k));
  // The controller is descheduled for 200 ms while the bus keeps going: 200 cycles of feedback queue up.
  for (int k = 5; k < 205; ++k) {
    rig.bus->send(circle(start, k));
    rig.deliver();
    testing::FakeClock::now_ns += 1'000'000;
    rig.robot->tick(testing::FakeClock::now_ns, rig.out);
    rig.flush();
  }
  RobotFeedback fb;
  int polls = 0;
  while (fb.sequence < 205 && polls < 10) {
    rig.bus->poll(fb);
    ++polls;
  }
  EXPECT_EQ(fb.sequence, 205u);
  EXPECT_GT(polls, 1);  // the backlog took more than one poll budget
  EXPECT_EQ(rig.bus->health().faults, bus_fault_none);
}

TEST_P(PoseBusTest, ErrorFramesBecomeBusOffAndErrorPassive) {
  Rig rig(test::pose_bus_settings(GetParam()));
  const Pose start = rig.robot->pose();
  rig.cycle(circle(start, 0));
  rig.robot_end.send(make_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_TX_PASSIVE));
  rig.cycle(circle(start, 1));
  EXPECT_EQ(rig.bus->health().faults, bus_fault_error_passive);
  rig.robot_end.send(make_error_frame(CAN_ERR_BUSOFF));
  rig.cycle(circle(start, 2));
  EXPECT_EQ(rig.bus->health().faults, bus_fault_error_passive | bus_fault_bus_off);
  EXPECT_EQ(rig.bus->health().errors, 2u);
  rig.bus->reset();
  rig.cycle(circle(start, 3));
  EXPECT_EQ(rig.bus->health().faults, bus_fault_none);
}

TEST_P(PoseBusTest, FullTransmitQueueIsTxOverflow) {
  Rig rig(test::pose_bus_settings(GetParam()));
  const Pose start = rig.robot->pose();
  rig.cycle(circle(start, 0));
  rig.controller.queue_full = true;
  rig.cycle(circle(start, 1));
  EXPECT_FALSE(rig.sent_ok);
  EXPECT_EQ(rig.bus->health().faults, bus_fault_tx_overflow);
}

TEST_P(PoseBusTest, UnrepresentableTargetIsRejectedNotSent) {
  Rig rig(test::pose_bus_settings(GetParam()));
  RobotCommand c = circle(rig.robot->pose(), 0);
  c.target.position.x() = GetParam() ? 3000.0 : 2.0;
  rig.cycle(c);
  EXPECT_FALSE(rig.sent_ok);
  EXPECT_EQ(rig.bus->health().faults, bus_fault_command_rejected);
  EXPECT_EQ(rig.bus->health().frames_sent, 0u);
}

INSTANTIATE_TEST_SUITE_P(ClassicAndFd, PoseBusTest, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? "fd" : "classic"; });

// A hold at the robot's pose for 10 cycles: the drives booted and enabled, the arm at rest. The hold, to go
// on.
RobotCommand settled_hold(Rig& rig) {
  RobotCommand hold;
  hold.target = rig.robot->pose();
  for (int k = 0; k < 10; ++k)
    rig.cycle(hold);
  return hold;
}

TEST(JointBus, StartsTheDrivesAndTracksACartesianPath) {
  Rig rig(test::joint_bus_settings());
  auto& robot = static_cast<robot_sim::JointRobot&>(*rig.robot);
  const Pose start = robot.pose();
  RobotCommand hold;
  hold.target = start;
  // Boot-up, NMT start, then shutdown → switch on → enable operation: a few cycles.
  int cycles = 0;
  while ((rig.feedback.robot_status & 0x7F) != 0x7F && cycles < 20) {
    rig.cycle(hold);
    ++cycles;
  }
  ASSERT_EQ(rig.feedback.robot_status & 0x7F, 0x7Fu) << "drives not enabled after " << cycles << " cycles";
  EXPECT_LE(cycles, 6);
  for (int i = 0; i < 7; ++i)
    EXPECT_EQ(robot.nmt_state(i), canopen::NmtState::operational);
  EXPECT_LT((rig.feedback.measured.position - start.position).norm(), 1e-6);  // enabling moved nothing

  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const RobotCommand c = circle(start, k);
    ASSERT_TRUE(rig.cycle(c));
    if (k > 100) worst = std::max(worst, (rig.feedback.measured.position - c.target.position).norm());
  }
  EXPECT_EQ(rig.bus->health().faults, bus_fault_none);
  EXPECT_LT(worst, 3e-3);  // one cycle of latency and a 10 ms drive lag at 0.13 m/s
  EXPECT_TRUE(kinematics::within_limits(kinematics::franka_panda(), robot.joints()));
  EXPECT_EQ(rig.robot->stats().missing_commands, 0u);
}

TEST(JointBus, EmergencyIsAFaultWithItsCodeAndResetRecovers) {
  Rig rig(test::joint_bus_settings());
  auto& robot = static_cast<robot_sim::JointRobot&>(*rig.robot);
  const RobotCommand hold = settled_hold(rig);
  ASSERT_EQ(rig.bus->health().faults, bus_fault_none);
  robot.inject_drive_fault(2, 0x2310, rig.out);
  rig.flush();
  for (int k = 0; k < 3; ++k)
    rig.cycle(hold);
  const BusHealth h = rig.bus->health();
  EXPECT_EQ(h.faults, bus_fault_robot_emergency);
  EXPECT_EQ(h.emergency_code, 0x2310);
  EXPECT_EQ(h.emergency_node, 3);
  EXPECT_TRUE(rig.feedback.robot_status & (1u << (8 + 2)));
  rig.bus->reset();
  for (int k = 0; k < 10; ++k)
    rig.cycle(hold);
  EXPECT_EQ(rig.bus->health().faults, bus_fault_none);
  EXPECT_EQ(robot.drive_state(2), canopen::DriveState::operation_enabled);
}

TEST(JointBus, UnreachableTargetIsRejectedAndTheArmHolds) {
  Rig rig(test::joint_bus_settings());
  const RobotCommand hold = settled_hold(rig);
  const auto before = static_cast<JointBus&>(*rig.bus).joint_targets();
  RobotCommand far = hold;
  far.enabled = true;
  far.target.position.z() += 2.0;  // 2 m above: outside the Panda's reach
  rig.cycle(far);
  EXPECT_EQ(rig.bus->health().faults, bus_fault_command_rejected);
  EXPECT_TRUE(static_cast<JointBus&>(*rig.bus).joint_targets().isApprox(before));
}

TEST(JointBus, SilentDrivesLoseHeartbeatAndFeedback) {
  Rig rig(test::joint_bus_settings());
  const RobotCommand hold = settled_hold(rig);
  rig.robot->faults().silent = true;
  for (int k = 0; k < 350; ++k)
    rig.cycle(hold);
  EXPECT_EQ(rig.bus->health().faults, bus_fault_feedback_timeout | bus_fault_heartbeat_lost);
}

}  // namespace
}  // namespace ildvs::bus
