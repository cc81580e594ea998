#include "safety/safety_gate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace ildvs::safety {
namespace {

constexpr double dt = 1e-3;
// Relative tolerance for "within the limit": the gate's own slack is 1e-12; rounding in the test's finite
// differences (jerk = Δ²v/dt²) is amplified by 1/dt², hence the looser bound on jerk.
constexpr double rel_tol = 1e-9;

GateLimits test_limits() {
  GateLimits l;
  l.linear = {0.25, Eigen::Vector3d(0.2, 0.2, 0.15), 1.0, 50.0};
  l.angular = {0.6, Eigen::Vector3d(0.5, 0.5, 0.4), 2.0, 100.0};
  l.workspace = {Eigen::Vector3d(0.2, -0.4, 0.1), Eigen::Vector3d(0.8, 0.4, 0.7)};
  return l;
}

Pose start_pose() {
  Pose p;
  p.position = Eigen::Vector3d(0.5, 0.0, 0.4);
  return p;
}

bool parallel(const Twist& a, const Twist& b) {
  return (a.normalized() - b.normalized()).norm() < 1e-12;
}

TEST(SafetyGate, LimitsAreValidAndStopBoundIsFinite) {
  const GateLimits l = test_limits();
  EXPECT_TRUE(is_valid(l));
  GateLimits bad = l;
  bad.linear.jerk = 0.0;
  EXPECT_FALSE(is_valid(bad));
  bad = l;
  bad.workspace.max.x() = bad.workspace.min.x();
  EXPECT_FALSE(is_valid(bad));
  // 0.25/1 + 3·1/50 + 2 ms
  EXPECT_NEAR(stop_time_bound(l.linear, dt), 0.25 + 0.06 + 0.002, 1e-12);
}

TEST(SafetyGate, SmallRequestIsReachedExactlyAfterTheRamp) {
  SafetyGate gate(test_limits(), dt);
  gate.reset(start_pose());
  Twist request;
  request << 0.05, -0.02, 0.01, 0.1, 0.0, -0.05;
  GateOutput out;
  for (int k = 0; k < 1000; ++k)
    out = gate.step(request);
  EXPECT_LT((out.velocity_base - request).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(out.scale, 1.0);
  EXPECT_EQ(out.flags & (gate_velocity_scaled | gate_rate_limited), 0u);
}

TEST(SafetyGate, FirstCycleFromRestIsJerkLimited) {
  SafetyGate gate(test_limits(), dt);
  gate.reset(start_pose());
  Twist request = Twist::Zero();
  request[0] = 0.1;
  const GateOutput out = gate.step(request);
  // One jerk step: a = J·dt = 0.05 m/s², v = a·dt.
  EXPECT_NEAR(out.acceleration_base[0], 50.0 * dt, 1e-12);
  EXPECT_NEAR(out.velocity_base[0], 50.0 * dt * dt, 1e-15);
  EXPECT_TRUE(out.flags & gate_rate_limited);
}

TEST(SafetyGate, ScalingKeepsTheDirectionAndMeetsEveryVelocityLimit) {
  const GateLimits l = test_limits();
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  std::uniform_real_distribution<double> mag(-3.0, 3.0);
  for (int i = 0; i < 20000; ++i) {
    Twist t;
    for (int j = 0; j < 6; ++j)
      t[j] = n(rng) * std::pow(10.0, mag(rng));
    const ScaleResult s = velocity_scale(l, t, start_pose().position);
    ASSERT_GE(s.scale, 0.0);
    ASSERT_LE(s.scale, 1.0);
    const Twist scaled = s.scale * t;
    EXPECT_TRUE(parallel(scaled, t));
    EXPECT_LE(scaled.head<3>().norm(), l.linear.velocity_norm * (1 + rel_tol));
    EXPECT_LE(scaled.tail<3>().norm(), l.angular.velocity_norm * (1 + rel_tol));
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(std::abs(scaled[j]), l.linear.velocity_axis[j] * (1 + rel_tol));
      EXPECT_LE(std::abs(scaled[3 + j]), l.angular.velocity_axis[j] * (1 + rel_tol));
    }
    // Scaling is the least needed: one limit is active whenever the twist was scaled.
    if (s.scale < 1.0) {
      const double tightest =
          std::max({scaled.head<3>().norm() / l.linear.velocity_norm,
                    scaled.tail<3>().norm() / l.angular.velocity_norm,
                    (scaled.head<3>().cwiseAbs().cwiseQuotient(l.linear.velocity_axis)).maxCoeff(),
                    (scaled.tail<3>().cwiseAbs().cwiseQuotient(l.angular.velocity_axis)).maxCoeff()});
      EXPECT_NEAR(tightest, 1.0, 1e-9);
    }
  }
}

TEST(SafetyGate, ConstantOverLimitRequestSettlesOnTheScaledRequestInTheSameDirection) {
  SafetyGate gate(test_limits(), dt);
  gate.reset(start_pose());
  Twist request;
  request << 3.0, -1.0, 0.5, 2.0, 4.0, -1.0;  // far beyond the limits
  GateOutput out;
  for (int k = 0; k < 600; ++k)
    out = gate.step(request);  // settles in ~0.25 s, still far from the walls
  EXPECT_TRUE(parallel(out.velocity_base, request));
  EXPECT_LT(out.scale, 0.2);
  EXPECT_TRUE(out.flags & gate_velocity_scaled);
}

TEST(SafetyGate, NonFiniteRequestFaultsAndStopsWithinTheBound) {
  const GateLimits l = test_limits();
  SafetyGate gate(l, dt);
  gate.reset(start_pose());
  Twist request = Twist::Zero();
  request[1] = 0.2;
  request[5] = 0.4;
  for (int k = 0; k < 1000; ++k)
    gate.step(request);
  ASSERT_GT(gate.velocity().norm(), 0.1);
  Twist nan_request = request;
  nan_request[2] = std::numeric_limits<double>::quiet_NaN();
  const double bound = std::max(stop_time_bound(l.linear, dt), stop_time_bound(l.angular, dt));
  const int bound_cycles = static_cast<int>(std::ceil(bound / dt));
  GateOutput out;
  for (int k = 0; k < bound_cycles; ++k) {
    out = gate.step(nan_request);
    ASSERT_TRUE(out.fault());
    ASSERT_TRUE(out.velocity_base.allFinite());
    ASSERT_TRUE(out.target.position.allFinite());
  }
  EXPECT_LT(out.velocity_base.norm(), 1e-9);
}

TEST(SafetyGate, ApproachingAWallSlowsDownAndNeverLeavesTheBox) {
  const GateLimits l = test_limits();
  SafetyGate gate(l, dt);
  gate.reset(start_pose());
  Twist request = Twist::Zero();
  request[0] = 0.2;  // towards x_max = 0.8 from 0.5
  GateOutput out;
  bool wall_scaled = false;
  for (int k = 0; k < 5000; ++k) {
    out = gate.step(request);
    ASSERT_LE(out.target.position.x(), l.workspace.max.x());
    wall_scaled |= (out.flags & gate_wall_scaled) != 0;
  }
  EXPECT_TRUE(wall_scaled);
  EXPECT_GT(out.target.position.x(), l.workspace.max.x() - 0.01);  // it got close
  EXPECT_LT(out.velocity_base[0], 0.02);                           // and is nearly stopped there
}

// Every stop ends at rest, exactly. Random motions, then zero: before the rest threshold 9 of these 200 froze
// at ~1e-164 m/s (the squared norm of such a velocity underflows to 0), at_rest() never held, and the daemon
// could not finish a shutdown from hold (found in `ildvs demo --task cup`).
TEST(SafetyGate, EveryStopEndsExactlyAtRest) {
  const GateLimits l = test_limits();
  const int stop_cycles = static_cast<int>(std::ceil(stop_time_bound(l.angular, dt) / dt)) + 1000;
  std::mt19937 rng(1);
  std::normal_distribution<double> speed(0.0, 0.05);
  int not_at_rest = 0;
  for (int trial = 0; trial < 200; ++trial) {
    SafetyGate gate(l, dt);
    gate.reset(start_pose());
    Twist request;
    for (int k = 0; k < 2000; ++k) {
      if (k % 100 == 0) {
        for (int i = 0; i < 6; ++i)
          request[i] = speed(rng);
      }
      gate.step(request);
    }
    for (int k = 0; k < stop_cycles; ++k)
      gate.step(Twist::Zero());
    if (!gate.at_rest()) {
      ++not_at_rest;
      ADD_FAILURE() << "trial " << trial << ": velocity " << gate.velocity().transpose() << ", acceleration "
                    << gate.acceleration().transpose();
    }
  }
  EXPECT_EQ(not_at_rest, 0);
}

// Checks the limits on the sequence of emitted twists (finite differences of what the robot receives, not the
// gate's own bookkeeping).
struct LimitChecker {
  const GateLimits& l;
  Twist v_prev = Twist::Zero();
  Twist a_prev = Twist::Zero();
  double worst_velocity = 0.0;  // largest (value / limit) seen, per kind
  double worst_acceleration = 0.0;
  double worst_jerk = 0.0;

  void check(const GateOutput& out) {
    const Twist& v = out.velocity_base;
    ASSERT_TRUE(v.allFinite());
    ASSERT_TRUE(out.target.position.allFinite() && out.target.orientation.coeffs().allFinite());
    ASSERT_TRUE(l.workspace.contains(out.target.position));
    const Twist a = (v - v_prev) / dt;
    const Twist j = (a - a_prev) / dt;
    for (const auto* g : {&l.linear, &l.angular}) {
      const int o = g == &l.linear ? 0 : 3;
      worst_velocity = std::max(worst_velocity, v.segment<3>(o).norm() / g->velocity_norm);
      worst_velocity =
          std::max(worst_velocity, v.segment<3>(o).cwiseAbs().cwiseQuotient(g->velocity_axis).maxCoeff());
      worst_acceleration = std::max(worst_acceleration, a.segment<3>(o).norm() / g->acceleration);
      worst_jerk = std::max(worst_jerk, j.segment<3>(o).norm() / g->jerk);
    }
    v_prev = v;
    a_prev = a;
  }
};

// 10⁶ random requests, NaN, Inf and huge values included, in segments that hold a kind of request for a while
// and in white noise (the hardest case for the jerk limit): velocity, acceleration and jerk stay within their
// limits and the target stays in the workspace at every cycle.
TEST(SafetyGateFuzz, MillionRandomRequestsNeverBreakALimit) {
  const GateLimits l = test_limits();
  SafetyGate gate(l, dt);
  gate.reset(start_pose());
  LimitChecker checker{l};
  std::mt19937_64 rng(20240517);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_int_distribution<int> kind_of(0, 9);
  std::uniform_int_distribution<int> length_of(1, 400);
  std::uniform_int_distribution<int> axis_of(0, 5);
  std::uniform_real_distribution<double> decade(-2.0, 4.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  const auto random_twist = [&](double scale) {
    Twist t;
    for (int j = 0; j < 6; ++j)
      t[j] = normal(rng) * scale;
    return t;
  };
  constexpr int total = 1000000;
  int done = 0;
  int non_finite = 0;
  int scaled = 0;
  while (done < total) {
    const int kind = kind_of(rng);
    const int length = std::min(length_of(rng), total - done);
    Twist held = random_twist(std::pow(10.0, decade(rng)) * 0.1);
    for (int k = 0; k < length; ++k, ++done) {
      Twist request = held;
      switch (kind) {
        case 0:
          request = random_twist(std::pow(10.0, decade(rng)) * 0.1);
          break;  // white noise, any magnitude
        case 1:
          request[axis_of(rng)] = nan;
          break;
        case 2:
          request[axis_of(rng)] = (normal(rng) > 0 ? inf : -inf);
          break;
        case 3:
          request *= 1e300;
          break;
        case 4:
          request.setZero();
          break;
        case 5:
          request = -request;
          break;
        case 6:
          request += random_twist(0.01);
          break;  // noisy hold
        default:
          break;  // hold
      }
      const GateOutput out = gate.step(request);
      if (!request.allFinite()) {
        ++non_finite;
        ASSERT_TRUE(out.fault());
      } else {
        ASSERT_FALSE(out.fault());
        scaled += out.scale < 1.0 ? 1 : 0;
      }
      checker.check(out);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
  std::printf("worst velocity %.12f acceleration %.12f jerk %.12f (fractions of the limits)\n",
              checker.worst_velocity, checker.worst_acceleration, checker.worst_jerk);
  EXPECT_LE(checker.worst_velocity, 1.0 + rel_tol);
  EXPECT_LE(checker.worst_acceleration, 1.0 + 1e-6);
  EXPECT_LE(checker.worst_jerk, 1.0 + 1e-6);  // Δ²v/dt² amplifies rounding by 10⁶
  // The fuzz reached the limits (it is not passing by staying gentle) and exercised the fault path.
  EXPECT_GT(checker.worst_velocity, 0.99);
  EXPECT_GT(checker.worst_acceleration, 0.99);
  EXPECT_GT(checker.worst_jerk, 0.99);
  EXPECT_GT(non_finite, 10000);
  EXPECT_GT(scaled, 10000);
}

}  // namespace
}  // namespace ildvs::safety
