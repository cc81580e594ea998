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
