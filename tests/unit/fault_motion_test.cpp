// The fault suite's judge of the commanded motion (tools/ildvs/fault/motion_check.hpp): synthetic status
// streams with known velocity and acceleration, timed by the command counter and not by the stamps.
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
  l.angular.velocity_norm = 0.6;
  l.angular.acceleration = 2.0;
  return l;
}

// A status every 10 cycles with v_x(t) = a·t, stamped with `stamp_jitter_ns(i)` added to the true time.
std::vector<ReceivedStatus> ramp(double a, int samples, std::int64_t (*stamp_jitter_ns)(int)) {
  std::vector<ReceivedStatus> h;
  for (int i = 0; i < samples; ++i) {
    ReceivedStatus r{};
    r.status.robot_commands_sent = static_cast<std::uint64_t>(10 * i);
    const double t = 10 * i * kPeriod;
    r.status.twist_cmd[0] = a * t;
    r.status.stamp_ns = static_cast<std::int64_t>(t * 1e9) + stamp_jitter_ns(i);
    h.push_back(r);
  }
  return h;
}

TEST(FaultMotionCheck, AnAccelerationAtTheLimitIsWithinWhateverTheStampsSay) {
  // Published 7 ms late every other sample: stamps 3 ms apart would make the ramp look 3x steeper.
  const auto h = ramp(1.0, 20, [](int i) -> std::int64_t { return i % 2 ? 7'000'000 : 0; });
  const MotionPeaks p = motion_peaks(h, 0, kPeriod);
  EXPECT_NEAR(p.linear_acceleration, 1.0, 1e-9);
  EXPECT_NEAR(p.linear_velocity, 0.19, 1e-9);
  EXPECT_EQ(p.samples, 20u);
  EXPECT_TRUE(judge_motion(p, limits()).within);
}

TEST(FaultMotionCheck, ASteeperRampIsNamedWithItsValue) {
  const auto h = ramp(1.5, 10, [](int) -> std::int64_t { return 0; });
  const MotionVerdict v = judge_motion(motion_peaks(h, 0, kPeriod), limits());
  EXPECT_FALSE(v.within);
  EXPECT_NE(v.exceeded.find("linear acceleration 1.5 m/s^2 > 1"), std::string::npos) << v.exceeded;
}

TEST(FaultMotionCheck, AVelocityAboveTheNormIsNamed) {
  auto h = ramp(0.0, 3, [](int) -> std::int64_t { return 0; });
  for (auto& r : h)
    r.status.twist_cmd[4] = 0.7;  // constant: no acceleration, too fast
  const MotionVerdict v = judge_motion(motion_peaks(h, 0, kPeriod), limits());
  EXPECT_FALSE(v.within);
  EXPECT_NE(v.exceeded.find("angular velocity 0.7"), std::string::npos) << v.exceeded;
  EXPECT_EQ(v.peaks.angular_acceleration, 0.0);
}

TEST(FaultMotionCheck, SamplesOfTheSameCycleAndBeforeTheWindowAreSkipped) {
  auto h = ramp(0.5, 10, [](int) -> std::int64_t { return 0; });
  // A burst: the same cycle published twice with a different twist (never seen, but it must not divide by 0).
  ReceivedStatus again = h.back();
  again.status.twist_cmd[0] += 1.0;
  h.push_back(again);
  const MotionPeaks p = motion_peaks(h, 0, kPeriod);
  EXPECT_TRUE(std::isfinite(p.linear_acceleration));
  EXPECT_NEAR(p.linear_acceleration, 0.5, 1e-9);
  EXPECT_GT(p.linear_velocity, 1.0);  // the velocity of every sample counts
  // From index 5 on only: half the samples.
  EXPECT_EQ(motion_peaks(h, 5, kPeriod).samples, 6u);
}

}  // namespace
}  // namespace ildvs::tools::fault
