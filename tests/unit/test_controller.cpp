// The controller's state machine and watchdogs in a simulated closed loop (control_rig.hpp): numbers that
// could be wrong — when a transition happens, how fast the twist reaches zero, what is refused — not just
// that it runs.
#include <gtest/gtest.h>

#include <limits>

#include "control/controller.hpp"
#include "control_rig.hpp"

namespace ildvs::control {
namespace {

using test::ControlRig;

double seconds(std::int64_t ns) {
  return static_cast<double>(ns) * 1e-9;
}

void arm_and_start(ControlRig& rig) {
  rig.run_for(0.1);  // feedback and features arrive
  ASSERT_TRUE(rig.controller().arm().accepted);
  rig.cycle();
  ASSERT_TRUE(rig.controller().start().accepted);
}

TEST(Controller, StartsIdleAndDisabled) {
  ControlRig rig;
  rig.run_for(0.05);
  EXPECT_EQ(rig.controller().state(), State::idle);
  EXPECT_FALSE(rig.last_command.enabled);
  EXPECT_EQ(rig.status().transition.reason, Reason::startup);
  EXPECT_TRUE(rig.controller().at_rest());
}

TEST(Controller, StartBeforeArmIsRefused) {
  ControlRig rig;
  rig.run_for(0.1);
  const Ack ack = rig.controller().start();
  EXPECT_FALSE(ack.accepted);
  EXPECT_EQ(ack.text.view(), "not armed: arm first");
  EXPECT_EQ(rig.controller().state(), State::idle);
}

TEST(Controller, ArmNeedsFreshFeedbackAndAStartNeedsFreshFeatures) {
  ControlRig rig;
  EXPECT_FALSE(rig.controller().arm().accepted);  // nothing received yet
  rig.camera_on = false;
  rig.run_for(0.05);
  ASSERT_TRUE(rig.controller().arm().accepted);
  rig.cycle();
  EXPECT_EQ(rig.controller().state(), State::armed);
  EXPECT_TRUE(rig.last_command.enabled);
  const Ack ack = rig.controller().start();
  EXPECT_FALSE(ack.accepted);
  EXPECT_EQ(ack.text.view(), "no fresh features");
}

TEST(Controller, DvsConvergesBelowTwoPixelsAndStopsMoving) {
  ControlRig rig;
  arm_and_start(rig);
  ASSERT_TRUE(rig.run_until_state(State::converged, 20.0)) << "eta " << rig.status().eta_px;
  EXPECT_EQ(rig.status().transition.reason, Reason::converged);
  EXPECT_LT(rig.status().eta_px, 2.0);
  rig.run_for(1.0);
  EXPECT_EQ(rig.controller().state(), State::converged);
  EXPECT_LT(rig.last_command.velocity_base.norm(), 1e-9);
}

TEST(Controller, StaleFeaturesHoldWithinTimeoutPlusOnePeriodAndStopWithinHoldDecel) {
  ControlRig rig;
  arm_and_start(rig);
  rig.run_for(0.5);  // moving now
  ASSERT_EQ(rig.controller().state(), State::servoing);
  ASSERT_GT(rig.last_command.velocity_base.norm(), 1e-3);
  rig.camera_on = false;
  ASSERT_TRUE(rig.run_until_state(State::hold, 1.0));
  const double age_at_hold = seconds(rig.status().transition.stamp_ns - rig.last_capture_ns);
  const auto& cfg = rig.controller().config();
  EXPECT_GT(age_at_hold, cfg.feature_timeout_s);
  EXPECT_LE(age_at_hold, cfg.feature_timeout_s + cfg.period_s() + 1e-9);
  EXPECT_EQ(rig.status().transition.reason, Reason::features_stale);
  const std::int64_t hold_ns = rig.status().transition.stamp_ns;
  ASSERT_TRUE(rig.run_until([&] { return rig.last_command.velocity_base.norm() == 0.0; }, 2.0));
  EXPECT_LE(seconds(test::g_sim_now_ns - hold_ns), cfg.hold_decel_s);
  EXPECT_EQ(rig.controller().state(), State::hold);  // no auto-resume by default
  rig.camera_on = true;
  rig.run_for(0.5);
  EXPECT_EQ(rig.controller().state(), State::hold);
  EXPECT_TRUE(rig.controller().start().accepted);  // the operator resumes
}

TEST(Controller, AutoResumeReturnsToServoingWhenFeaturesReturn) {
  auto cfg = test::rig_config();
  cfg.auto_resume = true;
  ControlRig rig(cfg);
  arm_and_start(rig);
  rig.run_for(0.3);
  rig.camera_on = false;
  ASSERT_TRUE(rig.run_until_state(State::hold, 1.0));
  rig.camera_on = true;
  ASSERT_TRUE(rig.run_until_state(State::servoing, 0.2));
  EXPECT_EQ(rig.status().transition.reason, Reason::features_resumed);
}

TEST(Controller, TargetLostHoldsWithItsReason) {
  ControlRig rig;
  arm_and_start(rig);
  rig.run_for(0.2);
  rig.target_lost = true;
  ASSERT_TRUE(rig.run_until_state(State::hold, 0.1));
  EXPECT_EQ(rig.status().transition.reason, Reason::target_lost);
}

TEST(Controller, LivelinessLostWhileServoingLatchesAFaultThatResetClears) {
  ControlRig rig;
  arm_and_start(rig);
  rig.run_for(0.2);
  rig.perception_alive = false;
  rig.cycle();
  EXPECT_EQ(rig.controller().state(), State::fault);
  EXPECT_EQ(rig.status().transition.reason, Reason::liveliness_lost);
  EXPECT_EQ(rig.status().fault_bits, fault_liveliness_lost);
  EXPECT_EQ(rig.status().fault_reason.view(), "perception liveliness lost: features writer not alive");
  // Latched: perception coming back does not clear it, and nothing but reset is accepted.
  rig.perception_alive = true;
  rig.run_for(0.6);
  EXPECT_EQ(rig.controller().state(), State::fault);
  EXPECT_FALSE(rig.controller().arm().accepted);
  EXPECT_FALSE(rig.controller().start().accepted);
  EXPECT_TRUE(rig.controller().at_rest());  // decelerated and disabled
  EXPECT_FALSE(rig.last_command.enabled);
  const Ack ack = rig.controller().reset();
  EXPECT_TRUE(ack.accepted);
  rig.cycle();
  EXPECT_EQ(rig.controller().state(), State::idle);
  EXPECT_EQ(rig.status().fault_bits, fault_none);
  EXPECT_EQ(rig.status().transition.reason, Reason::reset_command);
  EXPECT_TRUE(rig.controller().arm().accepted);
}

TEST(Controller, RobotFeedbackTimeoutFaults) {
  ControlRig rig;
  arm_and_start(rig);
  rig.run_for(0.1);
  // The robot goes silent: polls return nothing from now on.
  bus::LoopbackRobotConfig silent;
  silent.initial = rig.robot().measured();
  silent.silent_after_s = 0.0;
  rig.robot() = bus::LoopbackRobot(silent, &test::sim_clock);
  const std::int64_t silent_since = test::g_sim_now_ns;
  ASSERT_TRUE(rig.run_until_state(State::fault, 0.5));
  EXPECT_EQ(rig.status().transition.reason, Reason::feedback_timeout);
  EXPECT_EQ(rig.status().fault_bits, fault_feedback_timeout);
  const double after = seconds(rig.status().transition.stamp_ns - silent_since);
  EXPECT_GT(after, rig.controller().config().feedback_timeout_s - 0.002);
  EXPECT_LE(after, rig.controller().config().feedback_timeout_s + 0.002);
}

TEST(Controller, BusFaultAndOverrunStreakFault) {
  {
    ControlRig rig;
    arm_and_start(rig);
    bus::LoopbackRobotConfig faulty;
    faulty.initial = rig.robot().measured();
    faulty.fault_after_s = 0.0;
    rig.robot() = bus::LoopbackRobot(faulty, &test::sim_clock);
    rig.run_for(0.01);
    EXPECT_EQ(rig.controller().state(), State::fault);
    EXPECT_EQ(rig.status().fault_bits, fault_bus);
    // The reason names the bus fault bits (operators read status, not bit masks).
    EXPECT_NE(std::string(rig.status().fault_reason.view()).find(": robot_emergency"), std::string::npos)
        << rig.status().fault_reason.view();
  }
  {
    ControlRig rig;
    arm_and_start(rig);
    rig.overrun_streak = rig.controller().config().overrun_fault_streak - 1;
    rig.run_for(0.05);
    EXPECT_EQ(rig.controller().state(), State::servoing);
    rig.overrun_streak += 1;
    rig.cycle();
    EXPECT_EQ(rig.controller().state(), State::fault);
    EXPECT_EQ(rig.status().transition.reason, Reason::overrun_streak);
  }
}

TEST(Controller, StopDeceleratesThenDisables) {
  ControlRig rig;
  arm_and_start(rig);
  rig.run_for(0.5);
  ASSERT_GT(rig.last_command.velocity_base.norm(), 1e-3);
  EXPECT_TRUE(rig.controller().stop().accepted);
  rig.cycle();
  EXPECT_EQ(rig.controller().state(), State::idle);
  EXPECT_TRUE(rig.last_command.enabled);  // still braking
  ASSERT_TRUE(rig.run_until([&] { return !rig.last_command.enabled; }, 1.0));
  EXPECT_TRUE(rig.controller().at_rest());
  EXPECT_FALSE(rig.controller().stop().accepted);  // already idle
}

TEST(Controller, SchemesNeedingTheNodeAreRefusedWithoutAModel) {
  ControlRig rig;
  const Ack ack = rig.controller().set_scheme(Scheme::ildvs, SigmaSplit::full);
  EXPECT_FALSE(ack.accepted);
  EXPECT_EQ(rig.status().scheme, Scheme::dvs);
  EXPECT_TRUE(rig.controller().set_scheme(Scheme::dvs, SigmaSplit::full).accepted);
  EXPECT_EQ(rig.status().split, SigmaSplit::full);
}

// A σ source for tests: a constant twist, or NaN after a while.
class FakeSigma final : public SigmaSource {
 public:
  bool reset(const NodeFeatures& f0, const Pose& base_T_ee) noexcept override {
    f0_ = f0;
    belief_ = base_T_ee;
    steps_ = 0;
    return true;
  }
  SigmaSample step(double dt) noexcept override {
    ++steps_;
    SigmaSample s;
    s.sigma_base = sigma;
    if (nan_after >= 0 && steps_ > nan_after) s.sigma_base[0] = std::numeric_limits<double>::quiet_NaN();
    belief_ = integrate_base_twist(belief_, sigma, dt);
    s.belief = belief_;
    s.ok = true;
    return s;
  }
  Twist sigma = Twist::Zero();
  int nan_after = -1;
  NodeFeatures f0_ = NodeFeatures::Zero();

 private:
  Pose belief_;
  int steps_ = 0;
};

TEST(Controller, IlDvsStartsTheNodeFromTheMeasuredStateAndFaultsOnNonFiniteSigma) {
  FakeSigma sigma;
  sigma.sigma.tail<3>() = Eigen::Vector3d(0.0, 0.0, 0.05);
  sigma.nan_after = 300;
  auto cfg = test::rig_config();
  cfg.scheme.scheme = Scheme::ildvs;
  ControlRig rig(cfg, &sigma);
  arm_and_start(rig);
  // f0 is the measured box in NODE units: 100·(u_min/W, v_min/H, u_max/W, v_max/H).
  const CornerFeatures& c = rig.features().corners;
  EXPECT_NEAR(sigma.f0_[0], 100.0 * c[0] / 640.0, 1e-12);
  EXPECT_NEAR(sigma.f0_[1], 100.0 * c[1] / 480.0, 1e-12);
  EXPECT_NEAR(sigma.f0_[2], 100.0 * c[4] / 640.0, 1e-12);
  EXPECT_NEAR(sigma.f0_[3], 100.0 * c[5] / 480.0, 1e-12);
  rig.run_for(0.2);
  EXPECT_EQ(rig.controller().state(), State::servoing);
  EXPECT_TRUE(rig.status().belief_valid);
  ASSERT_TRUE(rig.run_until_state(State::fault, 0.5));
  EXPECT_EQ(rig.status().transition.reason, Reason::sigma_failed);
  EXPECT_TRUE(rig.controller().status().twist_cmd.allFinite());
}

TEST(Controller, ShutdownDeceleratesToRest) {
  ControlRig rig;
  arm_and_start(rig);
  rig.run_for(0.5);
  rig.controller().shutdown();
  rig.cycle();
  EXPECT_EQ(rig.status().transition.reason, Reason::shutdown);
  ASSERT_TRUE(rig.run_until([&] { return rig.controller().at_rest(); }, 1.0));
}

}  // namespace
}  // namespace ildvs::control
