// The controller's state machine and watchdogs in a simulated closed loop (control_rig.hpp): numbers that
// could be wrong — when a transition happens, how fast the twist reaches zero, what is refused — not just
// that it runs.
#include "control/controller.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "control_rig.hpp"
#include "core/so3.hpp"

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

TEST(Controller, ReportsTheImageErrorWhileNotServoing) {
  // Armed (and likewise hold or converged): the law does not run, yet η is the image error of the fresh
  // features, not zero: the evaluation and the operator read it.
  ControlRig rig;
  rig.run_for(0.2);
  ASSERT_TRUE(rig.controller().arm().accepted);
  rig.run_for(0.1);
  ASSERT_EQ(rig.controller().state(), State::armed);
  const double expected = (*rig.view_now() - rig.controller().config().desired).norm();
  ASSERT_GT(expected, 20.0);
  EXPECT_NEAR(rig.status().eta_px, expected, 1e-6);
  rig.camera_on = false;
  rig.run_for(0.3);  // stale now: η keeps its last value, and the feature age says it is old
  EXPECT_NEAR(rig.status().eta_px, expected, 1e-6);
  EXPECT_GT(rig.status().feature_age_s, rig.controller().config().feature_timeout_s);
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

TEST(Controller, ATablePlaneDepthConvergesLikeTheTrueDepthAndFaultsWhenTheRayMissesThePlane) {
  // The rig's target lies in the base plane z = 0, the camera below it looking up (+z): the plane's depth is
  // the true one.
  control::ControllerConfig c = test::rig_config();
  c.scheme.depth = DepthPolicy::on_table_plane(0.0);
  ControlRig rig(c);
  arm_and_start(rig);
  ASSERT_TRUE(rig.run_until_state(State::converged, 20.0)) << "eta " << rig.status().eta_px;
  EXPECT_LT(rig.status().eta_px, 2.0);
  // The plane behind the camera: no depth, so the law is refused (a fault, latched, the robot stopped).
  c.scheme.depth = DepthPolicy::on_table_plane(-1.0);
  ControlRig behind(c);
  arm_and_start(behind);
  behind.cycle();
  EXPECT_EQ(behind.controller().state(), State::fault);
  EXPECT_EQ(behind.status().transition.reason, Reason::law_failed);
  EXPECT_LT(behind.last_command.velocity_base.norm(), 1e-9);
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

// Another writer taking over as the features source means the perception this session started with fell
// silent: the session ends as for lost liveliness, although a writer (the new one) is alive.
TEST(Controller, AFeaturesSourceChangeWhileServoingEndsTheSession) {
  ControlRig rig;
  rig.features_source_changes = 3;  // changes before the session are no concern
  arm_and_start(rig);
  rig.run_for(0.2);
  EXPECT_EQ(rig.controller().state(), State::servoing);
  rig.features_source_changes = 4;
  rig.cycle();
  EXPECT_EQ(rig.controller().state(), State::fault);
  EXPECT_EQ(rig.status().fault_bits, fault_liveliness_lost);
  EXPECT_EQ(rig.status().fault_reason.view(),
            "perception liveliness lost: features source changed: the writer the session started with fell "
            "silent");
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

TEST(Controller, ABusFaultIsLatchedWithItsName) {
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

// One long stall of the RT thread is a fault of its own, although the loopback robot (like any robot that
// streams its feedback) answers at once after it, so no other watchdog sees anything wrong.
TEST(Controller, ASingleLateCycleFaultsWhateverTheFeedbackDoes) {
  ControlRig rig;
  arm_and_start(rig);
  rig.run_for(0.2);
  const std::int64_t bound = rig.controller().config().timing.max_late_ns;
  rig.stall(bound - 500'000);  // within the bound: an overrun, counted, nothing more
  rig.cycle();
  EXPECT_EQ(rig.controller().state(), State::servoing);
  EXPECT_EQ(rig.status().overruns_in_window, 1u);
  rig.run_for(0.05);
  rig.stall(bound + 1'000'000);
  rig.cycle();
  EXPECT_EQ(rig.controller().state(), State::fault);
  EXPECT_EQ(rig.status().transition.reason, Reason::late_cycle);
  EXPECT_EQ(rig.status().fault_bits, fault_loop_timing);
  EXPECT_GE(rig.status().feedback_age_s, 0.0);  // the robot's feedback was fresh: only the timing says it
  EXPECT_LT(rig.status().feedback_age_s, rig.controller().config().feedback_timeout_s);
  EXPECT_EQ(rig.status().fault_reason.view(),
            "control cycle started late: started 4000 us after its deadline > 3000 us");
}

// Overruns need not be consecutive to fault: one on-time cycle between late ones used to reset the streak, so
// a hog that left gaps could make half the cycles late forever.
TEST(Controller, OverrunsWithGapsBetweenThemFaultOnceTooManyFallInTheWindow) {
  ControlRig rig;
  arm_and_start(rig);
  rig.run_for(0.2);
  const auto& t = rig.controller().config().timing;
  const std::int64_t one_and_a_half = 3 * rig.period_ns() / 2;
  for (std::uint32_t i = 0; i + 1 < t.overrun_count; ++i) {
    rig.stall(one_and_a_half);
    rig.cycle();
    rig.run_for(0.01);  // on time in between
  }
  EXPECT_EQ(rig.controller().state(), State::servoing);
  EXPECT_EQ(rig.status().overruns_in_window, t.overrun_count - 1);
  rig.stall(one_and_a_half);
  rig.cycle();
  EXPECT_EQ(rig.controller().state(), State::fault);
  EXPECT_EQ(rig.status().transition.reason, Reason::overrun_rate);
  EXPECT_EQ(rig.status().fault_reason.view(), "deadline overruns: 20 overruns within 1.000 s (limit 20)");
}

TEST(Controller, OverrunsSpreadWiderThanTheWindowDoNotFault) {
  ControlRig rig;
  arm_and_start(rig);
  const auto& t = rig.controller().config().timing;
  for (std::uint32_t i = 0; i < 2 * t.overrun_count; ++i) {
    rig.stall(3 * rig.period_ns() / 2);
    rig.cycle();
    rig.run_for(0.06);  // 20 of them take 1.2 s, longer than the 1 s window
  }
  EXPECT_NE(rig.controller().state(), State::fault) << rig.status().fault_reason.view();
  EXPECT_LT(rig.status().overruns_in_window, t.overrun_count);
}

TEST(Controller, StopDeceleratesThenDisables) {
  ControlRig rig;
  arm_and_start(rig);
  rig.run_for(0.5);
  ASSERT_GT(rig.last_command.velocity_base.norm(), 1e-3);
  EXPECT_TRUE(rig.controller().stop().accepted);
  rig.cycle();
  EXPECT_EQ(rig.controller().state(), State::idle);
  EXPECT_TRUE(rig.last_command.enabled);        // still braking
  const Ack braking = rig.controller().stop();  // a second stop during the ramp
  EXPECT_TRUE(braking.accepted);
  EXPECT_EQ(braking.text.view(), "idle, decelerating to rest");
  ASSERT_TRUE(rig.run_until([&] { return !rig.last_command.enabled; }, 1.0));
  EXPECT_TRUE(rig.controller().at_rest());
  const Ack idle = rig.controller().stop();
  EXPECT_TRUE(idle.accepted);
  EXPECT_EQ(idle.text.view(), "already idle, at rest");
}

// A stop is never refused, whatever the state: whoever sends it learns the robot is being stopped.
TEST(Controller, AStopIsAcceptedInEveryState) {
  {
    ControlRig rig;
    rig.run_for(0.1);
    EXPECT_TRUE(rig.controller().stop().accepted);  // idle
    ASSERT_TRUE(rig.controller().arm().accepted);
    rig.cycle();
    EXPECT_TRUE(rig.controller().stop().accepted);  // armed
    EXPECT_EQ(rig.controller().state(), State::idle);
  }
  {
    ControlRig rig;
    arm_and_start(rig);
    rig.run_for(0.2);
    rig.camera_on = false;
    ASSERT_TRUE(rig.run_until_state(State::hold, 1.0));
    EXPECT_TRUE(rig.controller().stop().accepted);  // hold
    EXPECT_EQ(rig.controller().state(), State::idle);
  }
  {
    ControlRig rig;
    arm_and_start(rig);
    ASSERT_TRUE(rig.run_until_state(State::converged, 10.0));
    EXPECT_TRUE(rig.controller().stop().accepted);  // converged
    EXPECT_EQ(rig.controller().state(), State::idle);
  }
  {
    ControlRig rig;
    arm_and_start(rig);
    rig.run_for(0.2);
    rig.perception_alive = false;
    rig.cycle();
    ASSERT_EQ(rig.controller().state(), State::fault);
    const Ack ack = rig.controller().stop();  // fault: accepted, the fault stays latched
    EXPECT_TRUE(ack.accepted);
    EXPECT_EQ(ack.text.view(), "in fault, decelerating to rest (reset clears the fault)");
    rig.cycle();
    EXPECT_EQ(rig.controller().state(), State::fault);
    EXPECT_NE(rig.status().fault_bits, fault_none);
  }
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
    ++resets;
    return true;
  }
  SigmaSample step(double dt) noexcept override {
    ++steps_;
    SigmaSample s;
    const bool done = finished_after >= 0 && steps_ > finished_after;
    s.sigma_base = done ? Twist::Zero() : sigma;
    s.weight = done ? 0.0 : 1.0;
    s.finished = done;
    s.outside_envelope = outside_after >= 0 && steps_ > outside_after;
    if (s.outside_envelope) s.envelope_detail.append("position x 61.0 cm > 60.0 cm");
    if (nan_after >= 0 && steps_ > nan_after) s.sigma_base[0] = std::numeric_limits<double>::quiet_NaN();
    belief_ = integrate_base_twist(belief_, s.sigma_base, dt);
    s.belief = belief_;
    s.ok = true;
    return s;
  }
  Twist sigma = Twist::Zero();
  int nan_after = -1;
  int finished_after = -1;  // steps after which the imitation is over (σ zero, finished)
  int outside_after = -1;   // steps after which the belief is outside its envelope
  NodeFeatures f0_ = NodeFeatures::Zero();
  int resets = 0;

 private:
  Pose belief_;
  int steps_ = 0;
};

// A scheme or s* set while holding makes the NODE start again from the measured state when servoing resumes,
// by start or by auto_resume: DVS, hold, set_scheme ildvs, resume must not step a belief nobody reset.
TEST(Controller, ASchemeSetInHoldRestartsTheNodeOnResume) {
  FakeSigma sigma;
  auto cfg = test::rig_config();
  cfg.auto_resume = true;
  ControlRig rig(cfg, &sigma);
  arm_and_start(rig);  // DVS: the NODE is not started
  EXPECT_EQ(sigma.resets, 0);
  rig.run_for(0.2);
  rig.camera_on = false;
  ASSERT_TRUE(rig.run_until_state(State::hold, 1.0));
  const Ack ack = rig.controller().set_scheme(Scheme::ildvs, SigmaSplit::paper);
  ASSERT_TRUE(ack.accepted);
  EXPECT_EQ(ack.text.view(), "scheme set: the NODE restarts when servoing resumes");
  rig.camera_on = true;
  ASSERT_TRUE(rig.run_until_state(State::servoing, 0.3));
  EXPECT_EQ(rig.status().transition.reason, Reason::features_resumed);
  EXPECT_EQ(sigma.resets, 1);
  // From the measured view at the resume, not the view of the first start.
  const CornerFeatures& c = rig.features().filtered_corners;
  EXPECT_NEAR(sigma.f0_[0], 100.0 * c[0] / 640.0, 0.5);
  // A plain stall and resume continues the imitation where it paused: no restart.
  rig.camera_on = false;
  ASSERT_TRUE(rig.run_until_state(State::hold, 1.0));
  rig.camera_on = true;
  ASSERT_TRUE(rig.run_until_state(State::servoing, 0.3));
  EXPECT_EQ(sigma.resets, 1);
  // set_desired in hold restarts it too.
  rig.camera_on = false;
  ASSERT_TRUE(rig.run_until_state(State::hold, 1.0));
  ASSERT_TRUE(rig.controller().set_desired(rig.controller().config().desired).accepted);
  rig.camera_on = true;
  ASSERT_TRUE(rig.run_until_state(State::servoing, 0.3));
  EXPECT_EQ(sigma.resets, 2);
}

TEST(Controller, IlDvsStartsTheNodeFromTheMeasuredStateAndFaultsOnNonFiniteSigma) {
  FakeSigma sigma;
  sigma.sigma.tail<3>() = Eigen::Vector3d(0.0, 0.0, 0.05);
  sigma.nan_after = 300;
  auto cfg = test::rig_config();
  cfg.scheme.scheme = Scheme::ildvs;
  ControlRig rig(cfg, &sigma);
  arm_and_start(rig);
  // f0 is the measured box in NODE units: 100·(u_min/W, v_min/H, u_max/W, v_max/H).
  const CornerFeatures& c = rig.features().filtered_corners;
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

TEST(Controller, IilKeepsMovingWithoutFeaturesOnceStarted) {
  FakeSigma sigma;
  sigma.sigma.head<3>() = Eigen::Vector3d(0.02, 0.0, 0.0);
  auto cfg = test::rig_config();
  cfg.scheme.scheme = Scheme::iil;
  ControlRig rig(cfg, &sigma);
  arm_and_start(rig);
  rig.camera_on = false;  // the target is gone: DVS and IL-DVS would hold after feature_timeout_s
  rig.run_for(1.0);
  EXPECT_EQ(rig.controller().state(), State::servoing);
  EXPECT_NEAR(rig.status().twist_cmd[0], 0.02, 1e-3);  // σ, plus the pull towards the belief
  rig.target_lost = true;
  rig.camera_on = true;
  rig.run_for(0.5);
  EXPECT_EQ(rig.controller().state(), State::servoing);
}

TEST(Controller, IilHoldsWhenTheBeliefLeavesTheEnvelopeAndSaysWhich) {
  FakeSigma sigma;
  sigma.sigma.head<3>() = Eigen::Vector3d(0.02, 0.0, 0.0);
  sigma.outside_after = 400;
  auto cfg = test::rig_config();
  cfg.scheme.scheme = Scheme::iil;
  cfg.auto_resume = true;  // an envelope hold must not resume on fresh features
  ControlRig rig(cfg, &sigma);
  arm_and_start(rig);
  ASSERT_TRUE(rig.run_until_state(State::hold, 1.0));
  EXPECT_EQ(rig.status().transition.reason, Reason::node_envelope);
  EXPECT_EQ(rig.status().transition.detail.view(), "position x 61.0 cm > 60.0 cm");
  rig.run_for(1.0);
  EXPECT_EQ(rig.controller().state(), State::hold);
  EXPECT_TRUE(rig.status().twist_cmd.isZero());
}

TEST(Controller, IlDvsConvergesOnlyOnceTheImitationIsOver) {
  FakeSigma sigma;  // σ = 0: the primary task alone converges, but the imitation runs for 6 s
  sigma.finished_after = 6000;
  auto cfg = test::rig_config();
  cfg.scheme.scheme = Scheme::ildvs;
  ControlRig rig(cfg, &sigma);
  arm_and_start(rig);
  ASSERT_TRUE(rig.run_until([&] { return rig.status().eta_px < cfg.converge_eta_px; }, 5.0));
  rig.run_for(5.9 - seconds(rig.status().stamp_ns - rig.status().transition.stamp_ns));
  EXPECT_EQ(rig.controller().state(), State::servoing);  // η has been small for a while: not yet
  ASSERT_TRUE(rig.run_until_state(State::converged, 1.0));
  EXPECT_NEAR(seconds(rig.status().transition.stamp_ns - rig.status().stamp_ns), 0.0, 1e-9);
}

TEST(Controller, AfterConvergingTheRobotStaysPut) {
  ControlRig rig;
  arm_and_start(rig);
  ASSERT_TRUE(rig.run_until_state(State::converged, 20.0));
  rig.run_for(1.0);  // the gate's deceleration
  const Pose at = rig.robot().measured();
  double worst_eta = 0.0;
  for (int i = 0; i < 100; ++i) {  // 10 s
    rig.run_for(0.1);
    worst_eta = std::max(worst_eta, (*rig.view_now() - rig.controller().config().desired).norm());
  }
  EXPECT_EQ(rig.controller().state(), State::converged);
  EXPECT_LT(worst_eta, 2.0);
  EXPECT_LT(angle_between_deg(rig.robot().measured().orientation, at.orientation), 0.5);
  EXPECT_LT((rig.robot().measured().position - at.position).norm(), 1e-4);
}

TEST(Controller, PaperSplitTracksTheBeliefsOrientation) {
  FakeSigma sigma;
  sigma.sigma.tail<3>() = Eigen::Vector3d(0.0, 0.0, 0.1);  // the belief turns 0.1 rad/s about base z
  auto cfg = test::rig_config();
  cfg.scheme.scheme = Scheme::ildvs;
  cfg.scheme.split = SigmaSplit::paper;
  ControlRig rig(cfg, &sigma);
  arm_and_start(rig);
  rig.run_for(1.5);
  ASSERT_EQ(rig.controller().state(), State::servoing);
  // The commanded orientation is the belief's (within the gate's rate limiting), not the measured pose plus
  // an integrated angular velocity.
  EXPECT_LT(angle_between_deg(rig.status().commanded.orientation, rig.status().belief.orientation), 0.2);
  EXPECT_NEAR(rig.status().twist_cmd[5], 0.1, 0.02);
}

// The rate at which η decays while the large projection alone acts (η > e1), from a log-linear fit.
double large_projection_decay_rate(test::ControlRig& rig, double e1_px) {
  std::vector<double> t, log_eta;
  for (int i = 0; i < 400 && rig.controller().state() == State::servoing; ++i) {
    rig.run_for(0.01);
    const auto view = rig.view_now();
    if (!view) break;
    const double eta = (*view - rig.controller().config().desired).norm();
    if (eta < 1.5 * e1_px) break;
    t.push_back(i * 0.01);
    log_eta.push_back(std::log(eta));
  }
  const double n = static_cast<double>(t.size());
  double st = 0, sl = 0, stt = 0, stl = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    st += t[i];
    sl += log_eta[i];
    stt += t[i] * t[i];
    stl += t[i] * log_eta[i];
  }
  return n < 10 ? 0.0 : -(n * stl - st * sl) / (n * stt - st * st);
}

TEST(Controller, PredictionKeepsTheDecayAtLambdaWhenTheFeaturesLag) {
  // Features describing the view of 0.8 s ago, as the paper's 50-frame average at 30 fps does.
  auto cfg = test::rig_config();
  cfg.scheme.law.lambda = 1.0;
  const Pose far_start{Eigen::Vector3d(0.12, -0.09, -0.55),
                       from_rotation_vector(Eigen::Vector3d(0.0, 0.0, 0.3))};
  double rate[2] = {0, 0};
  for (const bool predict : {true, false}) {
    cfg.predict_features = predict;
    ControlRig rig(cfg, nullptr, far_start);
    rig.features_lag_s = 0.8;
    arm_and_start(rig);
    rate[predict ? 0 : 1] = large_projection_decay_rate(rig, cfg.scheme.law.e1_px);
    if (predict) {
      EXPECT_GT(rig.status().prediction_s, 0.7);
    }
  }
  // Measured here: 1.02/s with the prediction, 0.22/s without (lambda = 1).
  EXPECT_NEAR(rate[0], 1.0, 0.3) << "with prediction";
  EXPECT_GT(std::abs(rate[1] - 1.0), 0.3)
      << "without prediction the lag alone spoils it (" << rate[1] << "/s)";
}

// The measured motion is watched, not only the commanded one: a robot that moves faster than the gate's
// limits allow (here: its measured pose jumps 2 cm, as a wrong joint reading or a runaway drive would show)
// faults, although every commanded twist was within the limits.
TEST(Controller, MeasuredMotionOverTheLimitsFaults) {
  ControlRig rig;
  arm_and_start(rig);
  rig.run_for(0.3);
  ASSERT_EQ(rig.controller().state(), State::servoing);
  // Servoing at the gate's limits is within them, measured too.
  EXPECT_LE(rig.status().measured_speed.linear_m_s, rig.controller().config().gate.linear.velocity_norm);
  bus::LoopbackRobotConfig jumped;
  jumped.initial = rig.robot().measured();
  jumped.initial.position.x() += 0.02;
  rig.robot() = bus::LoopbackRobot(jumped, &test::sim_clock);
  ASSERT_TRUE(rig.run_until_state(State::fault, 0.01));
  EXPECT_EQ(rig.status().transition.reason, Reason::measured_overspeed);
  EXPECT_EQ(rig.status().fault_bits, fault_measured_motion);
  EXPECT_GT(rig.status().measured_speed.linear_m_s, 1.2 * 0.25);
  EXPECT_LE(rig.status().twist_cmd.head<3>().norm(), 0.25 * (1 + 1e-9));
}

// Feedback that arrives in a burst (the robot answered a backlog of cycles at once after a stall on the way)
// carries many robot cycles under one reception stamp: on the robot's own counter it is the motion it was,
// and the watchdog does not read it as speed. A jump within one robot cycle is overspeed on both clocks.
TEST(Controller, ABurstOfFeedbackIsJudgedOnTheRobotsClockAndAJumpOnBoth) {
  Controller c(test::rig_config(), nullptr);
  std::int64_t now = 1'000'000'000;
  std::uint64_t sequence = 0;
  Pose p = test::start_pose();
  const auto cycle = [&](std::int64_t dt_ns, std::uint64_t counts, double dx_m) {
    now += dt_ns;
    sequence += counts;
    p.position.x() += dx_m;
    CycleInput in;
    in.now_ns = now;
    in.feedback_new = true;
    in.feedback.sequence = sequence;
    in.feedback.stamp_ns = now;
    in.feedback.measured = p;
    c.step(in);
  };
  for (int i = 0; i < 20; ++i)
    cycle(1'000'000, 1, 0.0);
  ASSERT_TRUE(c.arm().accepted);
  for (int i = 0; i < 100; ++i)
    cycle(1'000'000, 1, 0.0002);  // 0.2 m/s, by itself
  EXPECT_EQ(c.state(), State::armed);
  EXPECT_NEAR(c.status().measured_speed.linear_m_s, 0.2, 1e-6);
  cycle(1'000'000, 100, 0.02);  // 100 cycles of the same motion, received within 1 ms
  EXPECT_EQ(c.state(), State::armed) << c.status().fault_reason.view();
  for (int i = 0; i < 10; ++i)
    cycle(1'000'000, 1, 0.0002);
  EXPECT_EQ(c.state(), State::armed) << c.status().fault_reason.view();
  cycle(1'000'000, 1, 0.02);  // 2 cm in one robot cycle and one millisecond
  EXPECT_EQ(c.state(), State::fault);
  EXPECT_EQ(c.status().transition.reason, Reason::measured_overspeed);
}

TEST(Controller, TheMeasuredPositionLeavingTheWorkspaceFaults) {
  auto cfg = test::rig_config();
  cfg.measured_speed_margin = 1e3;  // only the workspace is judged here
  cfg.max_tracking_error_m = 10.0;
  ControlRig rig(cfg);
  arm_and_start(rig);
  rig.run_for(0.1);
  bus::LoopbackRobotConfig outside;
  outside.initial = rig.robot().measured();
  outside.initial.position.z() = cfg.gate.workspace.max.z() + 0.005;  // within the 10 mm margin
  rig.robot() = bus::LoopbackRobot(outside, &test::sim_clock);
  rig.cycle();
  rig.cycle();
  EXPECT_NE(rig.controller().state(), State::fault) << rig.status().fault_reason.view();
  outside.initial.position.z() = cfg.gate.workspace.max.z() + 0.02;
  rig.robot() = bus::LoopbackRobot(outside, &test::sim_clock);
  rig.cycle();
  rig.cycle();
  ASSERT_EQ(rig.controller().state(), State::fault);
  EXPECT_EQ(rig.status().transition.reason, Reason::workspace_left);
  EXPECT_EQ(rig.status().fault_bits, fault_workspace);
  EXPECT_EQ(rig.status().fault_reason.view(),
            "robot outside the workspace: z -0.0800 m is 0.0200 m outside [-0.800, -0.100]");
}

std::int64_t clock_ahead() noexcept {
  return test::g_sim_now_ns + 10'000'000;
}

// Feedback stamped after the cycle that reads it has no age the timeout can judge: a wrong bus clock is a
// fault, not "fresh" feedback forever.
TEST(Controller, FeedbackStampedInTheFutureFaults) {
  ControlRig rig;
  arm_and_start(rig);
  rig.run_for(0.1);
  bus::LoopbackRobotConfig ahead;
  ahead.initial = rig.robot().measured();
  rig.robot() = bus::LoopbackRobot(ahead, &clock_ahead);
  rig.cycle();
  ASSERT_EQ(rig.controller().state(), State::fault);
  EXPECT_EQ(rig.status().transition.reason, Reason::feedback_from_future);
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
