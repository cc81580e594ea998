// The fault suite's judge of the motion (tools/ildvs/fault/motion_check.hpp): synthetic status streams with
// known commanded velocity, acceleration and jerk and a known measured path, timed by the command counter and
// the feedback's age, never by the stamps.
#include <gtest/gtest.h>

#include <cmath>

#include "fault/motion_check.hpp"

namespace ildvs::tools::fault {
namespace {

constexpr double kPeriod = 1e-3;

safety::GateLimits limits() {
  safety::GateLimits l;
  l.linear.velocity_norm = 0.25;
  l.linear.acceleration = 1.0;
  l.linear.jerk = 50.0;
  l.angular.velocity_norm = 0.6;
  l.angular.acceleration = 2.0;
  l.angular.jerk = 100.0;
  return l;
}

// A status every 10 cycles of a motion along x with v(t) = a·t, its acceleration a, stamped with
// `stamp_jitter_ns(i)` added to the true time; the measured pose follows the command exactly, received
// `feedback_age_s(i)` before the cycle.
std::vector<ReceivedStatus> ramp(
    double a, int samples, std::int64_t (*stamp_jitter_ns)(int),
    double (*feedback_age_s)(int) = [](int) { return 0.0; }) {
  std::vector<ReceivedStatus> h;
  for (int i = 0; i < samples; ++i) {
    ReceivedStatus r{};
    r.status.robot_commands_sent = static_cast<std::uint64_t>(10 * i);
    const double t = 10 * i * kPeriod;
    r.status.twist_cmd[0] = a * t;
    r.status.accel_cmd[0] = a;
    r.status.stamp_ns = static_cast<std::int64_t>(t * 1e9) + stamp_jitter_ns(i);
    const double age = feedback_age_s(i);
    const double t_feedback = t - age;
    r.status.robot_feedback_age_s = age;
    r.status.pose_measured[0] = 0.5 * a * t_feedback * t_feedback;
    r.status.pose_measured[3] = 1.0;  // qw
    h.push_back(r);
  }
  return h;
}

TEST(FaultMotionCheck, AnAccelerationAtTheLimitIsWithinWhateverTheStampsSay) {
  // Published 7 ms late every other sample: stamps 3 ms apart would make the ramp look 3x steeper.
  const auto h = ramp(1.0, 20, [](int i) -> std::int64_t { return i % 2 ? 7'000'000 : 0; });
  const MotionPeaks p = motion_peaks(h, 0, kPeriod);
  EXPECT_NEAR(p.linear_acceleration, 1.0, 1e-12);
  EXPECT_NEAR(p.linear_velocity, 0.19, 1e-12);
  EXPECT_EQ(p.linear_jerk, 0.0);
  EXPECT_EQ(p.samples, 20u);
  EXPECT_NEAR(p.measured_linear_velocity, 0.17, 1e-9);  // the last 20 ms window's mean (160 to 180 ms)
  EXPECT_NEAR(p.measured_linear_acceleration, 1.0, 1e-9);
  EXPECT_TRUE(judge_motion(p, limits()).within) << judge_motion(p, limits()).exceeded;
}

TEST(FaultMotionCheck, ASteeperRampIsNamedWithItsValue) {
  const auto h = ramp(1.5, 10, [](int) -> std::int64_t { return 0; });
  const MotionVerdict v = judge_motion(motion_peaks(h, 0, kPeriod), limits());
  EXPECT_FALSE(v.within);
  EXPECT_NE(v.exceeded.find("commanded linear acceleration 1.5 m/s^2 > 1"), std::string::npos) << v.exceeded;
  EXPECT_NE(v.exceeded.find("measured linear acceleration 1.5 m/s^2 > 1.25"), std::string::npos)
      << v.exceeded;
}

// The jerk: the commanded acceleration may change by at most J·dt a cycle, so over the 10 cycles between two
// samples by 10·J·dt.
TEST(FaultMotionCheck, TheCommandedJerkIsJudgedOverTheCyclesBetweenSamples) {
  auto h = ramp(0.0, 10, [](int) -> std::int64_t { return 0; });
  for (std::size_t i = 0; i < h.size(); ++i)
    h[i].status.accel_cmd[0] = 0.5 * static_cast<double>(i % 2);  // 0.5 m/s² per 10 ms: 50 m/s³, the limit
  EXPECT_TRUE(judge_motion(motion_peaks(h, 0, kPeriod), limits()).within);
  h[5].status.accel_cmd[0] += 0.1;  // a step: 0.6 m/s² in 10 ms is 60 m/s³
  const MotionVerdict v = judge_motion(motion_peaks(h, 0, kPeriod), limits());
  EXPECT_FALSE(v.within);
  EXPECT_NEAR(v.peaks.linear_jerk, 60.0, 1e-9);
  EXPECT_NE(v.exceeded.find("commanded linear jerk 60 m/s^3 > 50"), std::string::npos) << v.exceeded;
}

TEST(FaultMotionCheck, AVelocityAboveTheNormIsNamed) {
  auto h = ramp(0.0, 3, [](int) -> std::int64_t { return 0; });
  for (auto& r : h)
    r.status.twist_cmd[4] = 0.7;  // constant: no acceleration, too fast
  const MotionVerdict v = judge_motion(motion_peaks(h, 0, kPeriod), limits());
  EXPECT_FALSE(v.within);
  EXPECT_NE(v.exceeded.find("commanded angular velocity 0.7"), std::string::npos) << v.exceeded;
  EXPECT_EQ(v.peaks.angular_acceleration, 0.0);
}

// What the robot did, on its feedback's time base: a robot running away at 0.4 m/s while the command is
// within the limits is named, and the feedback ages (up to 3 ms of scheduling delay) do not make a robot at
// the limit look too fast.
TEST(FaultMotionCheck, TheMeasuredMotionIsJudgedOnTheFeedbacksTimeBase) {
  auto h = ramp(
      0.0, 30, [](int) -> std::int64_t { return 0; }, [](int i) { return i % 3 == 0 ? 0.003 : 0.0005; });
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double t = 10.0 * static_cast<double>(i) * kPeriod - h[i].status.robot_feedback_age_s;
    h[i].status.twist_cmd[1] = 0.25;
    h[i].status.pose_measured[1] = 0.25 * t;
  }
  const MotionPeaks at_limit = motion_peaks(h, 0, kPeriod);
  EXPECT_NEAR(at_limit.measured_linear_velocity, 0.25, 1e-9);
  EXPECT_TRUE(judge_motion(at_limit, limits()).within) << judge_motion(at_limit, limits()).exceeded;
  for (std::size_t i = 15; i < h.size(); ++i)
    h[i].status.pose_measured[0] = 0.4 * 10.0 * static_cast<double>(i - 15) * kPeriod;  // runs away along x
  const MotionVerdict v = judge_motion(motion_peaks(h, 0, kPeriod), limits());
  EXPECT_FALSE(v.within);
  EXPECT_NE(v.exceeded.find("measured linear velocity"), std::string::npos) << v.exceeded;
  EXPECT_EQ(v.exceeded.find("commanded"), std::string::npos) << v.exceeded;
}

TEST(FaultMotionCheck, SamplesOfTheSameCycleAndBeforeTheWindowAreSkipped) {
  auto h = ramp(0.5, 10, [](int) -> std::int64_t { return 0; });
  // A burst: the same cycle published twice (one per applied command); it must not divide by 0.
  ReceivedStatus again = h.back();
  again.status.accel_cmd[0] += 1.0;
  h.push_back(again);
  const MotionPeaks p = motion_peaks(h, 0, kPeriod);
  EXPECT_TRUE(std::isfinite(p.linear_jerk));
  EXPECT_EQ(p.linear_jerk, 0.0);
  EXPECT_NEAR(p.linear_acceleration, 1.5, 1e-12);  // every sample's acceleration counts
  // From index 5 on only: half the samples.
  EXPECT_EQ(motion_peaks(h, 5, kPeriod).samples, 6u);
}

}  // namespace
}  // namespace ildvs::tools::fault
