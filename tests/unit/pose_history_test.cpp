// The controller's measured-pose history (control/pose_history.hpp) and σ's fade (control/sigma_weight.hpp,
// control/node_sigma.hpp).
#include "control/pose_history.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "control/node_sigma.hpp"
#include "control/sigma_weight.hpp"
#include "core/so3.hpp"
#include "node_test_model.hpp"

namespace ildvs::control {
namespace {

Pose pose_at(double t) {
  return {Eigen::Vector3d(0.1 * t, 0.0, 0.5), from_rotation_vector(Eigen::Vector3d(0.0, 0.0, 0.2 * t))};
}

constexpr std::int64_t ms = 1'000'000;

TEST(PoseHistory, InterpolatesBetweenHeldPoses) {
  PoseHistory h(100);
  for (int i = 0; i < 50; ++i)
    h.push(i * ms, pose_at(i * 1e-3));
  const auto p = h.at(10 * ms + ms / 2, 0);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->position.x(), 0.1 * 10.5e-3, 1e-12);
  EXPECT_NEAR(angle_between_deg(p->orientation, pose_at(10.5e-3).orientation), 0.0, 1e-9);
  EXPECT_NEAR(h.at(0, 0)->position.x(), 0.0, 1e-15);
}

TEST(PoseHistory, KnowsNothingBeforeItsOldestOrFarAfterItsNewestPose) {
  PoseHistory h(10);
  for (int i = 0; i < 25; ++i)  // wraps: holds 15..24 ms
    h.push(i * ms, pose_at(i * 1e-3));
  EXPECT_EQ(h.size(), 10u);
  EXPECT_FALSE(h.at(14 * ms, 0));
  EXPECT_TRUE(h.at(15 * ms, 0));
  EXPECT_TRUE(h.at(24 * ms + 2 * ms, 3 * ms));  // "now" a little after the last feedback: the newest pose
  EXPECT_NEAR(h.at(26 * ms, 3 * ms)->position.x(), 0.1 * 24e-3, 1e-15);
  EXPECT_FALSE(h.at(24 * ms + 4 * ms, 3 * ms));
}

TEST(PoseHistory, IgnoresARepeatedOrOlderStamp) {
  PoseHistory h(10);
  h.push(5 * ms, pose_at(0.005));
  h.push(5 * ms, pose_at(9.0));
  h.push(4 * ms, pose_at(9.0));
  EXPECT_EQ(h.size(), 1u);
  EXPECT_NEAR(h.at(5 * ms, 0)->position.x(), 0.0005, 1e-15);
}

TEST(SigmaWeight, FadesOverItsTimeWithZeroSlopeAtBothEnds) {
  SigmaWeight w(0.5);
  const double dt = 1e-3;
  double previous = w.value(), steepest = 0.0;
  int steps = 0;
  while (w.value() > 0.0 && steps < 10000) {
    const double now = w.step(0.0, dt);
    steepest = std::max(steepest, (previous - now) / dt);
    if (steps == 0) {
      EXPECT_LT(previous - now, 1e-4);  // starts with zero slope: 1.2e-5 where a linear ramp steps 2e-3
    }
    previous = now;
    ++steps;
  }
  EXPECT_EQ(steps, 500);                   // exactly fade_s
  EXPECT_NEAR(steepest, 1.5 / 0.5, 0.01);  // smoothstep's peak slope 3/2 per fade time
  const double up = w.step(1.0, dt);       // and it comes back as gently
  EXPECT_GT(up, 0.0);
  EXPECT_LT(up, 1e-4);
}

TEST(NodeSigma, FadesOutOncePastTauOneAndTheBeliefStopsWithIt) {
  const node::NodeModel model = node::testing::make_test_model(3);
  NodeSigmaParams params;
  params.end_fade_s = 0.8;
  NodeSigma sigma(model, params);
  ASSERT_TRUE(sigma.reset(NodeFeatures(40, 50, 70, 90), node::testing::test_start_pose()));
  const double dt = 1e-3;
  const double tau_one_s = 1.0 / model.tau_per_second();  // 12.475 s at 40 Hz, 500 samples
  SigmaSample s;
  double largest_step = 0.0;
  Twist previous = Twist::Zero();
  int steps = 0;
  for (; steps < static_cast<int>((tau_one_s + 2.0) / dt); ++steps) {
    s = sigma.step(dt);
    ASSERT_TRUE(s.ok);
    if (steps > 0) largest_step = std::max(largest_step, (s.sigma_base - previous).norm());
    previous = s.sigma_base;
    if (s.finished) break;
  }
  ASSERT_TRUE(s.finished);
  EXPECT_NEAR(steps * dt, tau_one_s + params.end_fade_s, 0.01);
  EXPECT_TRUE(s.sigma_base.isZero());
  EXPECT_EQ(s.weight, 0.0);
  // σ changes by a small amount per period throughout (no step for the gate to catch).
  EXPECT_LT(largest_step, 1e-3);
  // From now on nothing moves.
  const Pose frozen = s.belief;
  for (int i = 0; i < 1000; ++i)
    s = sigma.step(dt);
  EXPECT_TRUE(s.sigma_base.isZero());
  EXPECT_EQ(s.belief.position, frozen.position);
  EXPECT_GE(s.phase, 1.0);
}

}  // namespace
}  // namespace ildvs::control

namespace ildvs::control {
namespace {

TEST(NodeSigma, LeavingTheEnvelopeFadesSigmaWithoutAStepAndSaysWhich) {
  node::NodeModel model = node::testing::make_test_model(3);
  NodeSigmaParams params;
  params.end_fade_s = 0.5;
  const Pose start = node::testing::test_start_pose();
  const NodeFeatures f0(40, 50, 70, 90);
  // An envelope around the start's own state, 2 cm wide in position: the test model's motion leaves it soon.
  const node::StateVector x0 = model.state.to_state(f0, start);
  model.envelope.lower = x0 - node::StateVector::Constant(1e6);
  model.envelope.upper = x0 + node::StateVector::Constant(1e6);
  model.envelope.lower.segment<3>(node::kPositionOffset) = x0.segment<3>(node::kPositionOffset).array() - 2.0;
  model.envelope.upper.segment<3>(node::kPositionOffset) = x0.segment<3>(node::kPositionOffset).array() + 2.0;
  model.envelope.margin = node::StateVector::Constant(1.0);
  NodeSigma sigma(model, params);
  ASSERT_TRUE(sigma.reset(f0, start));
  SigmaSample s;
  Twist previous = Twist::Zero();
  double largest_step = 0.0;
  bool left = false;
  for (int i = 0; i < 8000; ++i) {
    s = sigma.step(1e-3);
    if (i > 0) largest_step = std::max(largest_step, (s.sigma_base - previous).norm());
    previous = s.sigma_base;
    if (s.outside_envelope && !left) {
      left = true;
      EXPECT_NE(s.envelope_detail.view().find("position"), std::string_view::npos)
          << s.envelope_detail.view();
      EXPECT_NE(s.envelope_detail.view().find("beyond ["), std::string_view::npos)
          << s.envelope_detail.view();
    }
  }
  ASSERT_TRUE(left);
  EXPECT_EQ(s.weight, 0.0);  // stopped outside, within bounds + margin
  EXPECT_TRUE(s.sigma_base.isZero());
  EXPECT_FALSE(s.finished);  // stopped by the envelope, not by the end of the imitation
  EXPECT_LT(largest_step, 1e-3);
  const node::StateVector x = model.state.to_state(s.belief_state.segment<4>(0), s.belief);
  // It crossed range + margin (3 cm) and stopped within the fade (0.5 s) after that.
  const double reach =
      (x.segment<3>(node::kPositionOffset) - x0.segment<3>(node::kPositionOffset)).cwiseAbs().maxCoeff();
  EXPECT_GT(reach, 3.0);
  EXPECT_LT(reach, 5.0);
}

}  // namespace
}  // namespace ildvs::control
