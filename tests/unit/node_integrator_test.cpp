// NodeIntegrator: the state map, the time scaling and the SI twist σ, checked against the belief it
// integrates.
#include "node/node_integrator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/frames.hpp"
#include "core/so3.hpp"
#include "node_test_model.hpp"

namespace ildvs::node {
namespace {

using testing::make_test_model;
using testing::test_start_features;
using testing::test_start_pose;

double rotation_distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2.0 * orientation_error(a, b);  // full angle, radians
}

TEST(NodeStateMap, PoseRoundTrip) {
  StateMap map;
  map.goal = from_rotation_vector(Eigen::Vector3d(0.3, -1.2, 0.5));
  const Pose pose = test_start_pose();
  const StateVector x = map.to_state(test_start_features(), pose);
  EXPECT_EQ(map.features(x), test_start_features());
  EXPECT_NEAR((x.segment<3>(kPositionOffset) - 100.0 * pose.position).norm(), 0.0, 1e-12);  // centimetres
  const Pose back = map.pose(x);
  EXPECT_NEAR((back.position - pose.position).norm(), 0.0, 1e-12);
  EXPECT_NEAR(rotation_distance(back.orientation, pose.orientation), 0.0, 1e-9);
  // r = 100·(half-angle vector) relative to the goal.
  EXPECT_NEAR(x.segment<3>(kOrientationOffset).norm(),
              100.0 * 0.5 * rotation_distance(pose.orientation, map.goal), 1e-9);
  // The goal itself is r = 0; the opposite-sign quaternion is the same orientation and the same r.
  EXPECT_NEAR(map.orientation_state(map.goal).norm(), 0.0, 1e-12);
  const Eigen::Quaterniond flipped(-pose.orientation.coeffs());
  EXPECT_NEAR((map.orientation_state(flipped) - x.segment<3>(kOrientationOffset)).norm(), 0.0, 1e-12);
}

// The twist of a motion through x at rate ẋ equals the finite-difference velocity of the pose it encodes.
TEST(NodeStateMap, BaseTwistMatchesPoseDerivative) {
  StateMap map;
  map.goal = from_rotation_vector(Eigen::Vector3d(0.3, -1.2, 0.5));
  StateVector x = map.to_state(test_start_features(), test_start_pose());
  StateVector rate;
  rate << 1, 2, 3, 4, 5.0, -3.0, 2.0, 20.0, -35.0, 12.0;  // per second: cm/s and 100·half-angle/s
  for (int trial = 0; trial < 3; ++trial) {
    x.segment<3>(kOrientationOffset) *= 1.0 + 0.5 * trial;  // up to ~120° from the goal
    const double eps = 1e-6;
    const Pose a = map.pose(x - eps * rate);
    const Pose b = map.pose(x + eps * rate);
    const Eigen::Vector3d v_fd = (b.position - a.position) / (2 * eps);
    const Eigen::Vector3d w_fd = rotation_vector(b.orientation * a.orientation.conjugate()) / (2 * eps);
    const Twist twist = map.base_twist(x, rate);
    EXPECT_NEAR((twist.head<3>() - v_fd).norm(), 0.0, 1e-8) << trial;
    EXPECT_NEAR((twist.tail<3>() - w_fd).norm(), 0.0, 1e-6 * w_fd.norm()) << trial;
    EXPECT_GT(w_fd.norm(), 0.5);  // the case is not trivial
    // The naive ω = 2ρ̇ (log-map derivative, docs/design.md §7) is measurably wrong here.
    const Eigen::Vector3d naive =
        map.pose(x).orientation * (2.0 * rate.segment<3>(kOrientationOffset) / 100.0);
    EXPECT_GT((naive - w_fd).norm(), 0.02 * w_fd.norm()) << trial;
  }
}

TEST(NodeIntegrator, OneDemoPeriodIsOneTrainingEulerStep) {
  const NodeModel model = make_test_model();
  NodeIntegrator node(model);
  ASSERT_EQ(node.reset(test_start_features(), test_start_pose()), Status::ok);
  const StateVector x0 = node.state();
  const StateVector n0 = node.rate(x0);
  const NodeStep s = node.step(1.0 / model.demo_rate_hz);
  ASSERT_EQ(s.status, Status::ok);
  const StateVector expected = x0 + n0 / 499.0;  // Δτ = 1/(T − 1)
  EXPECT_NEAR((node.state() - expected).norm(), 0.0, 1e-12);
  EXPECT_NEAR(s.tau, 1.0 / 499.0, 1e-15);
  // Linear σ = (dp/dτ)/100 · f_demo/(T − 1) m/s.
  const Eigen::Vector3d v = n0.segment<3>(kPositionOffset) / 100.0 * 40.0 / 499.0;
  EXPECT_NEAR((s.sigma_base.head<3>() - v).norm(), 0.0, 1e-12);
  EXPECT_GT(v.norm(), 1e-3);
  EXPECT_EQ(s.belief_features, node.state().segment<4>(0));
}

TEST(NodeIntegrator, LongPeriodIsSplitIntoTrainingSteps) {
  const NodeModel model = make_test_model();
  NodeIntegrator a(model);
  NodeIntegrator b(model);
  ASSERT_EQ(a.reset(test_start_features(), test_start_pose()), Status::ok);
  ASSERT_EQ(b.reset(test_start_features(), test_start_pose()), Status::ok);
  a.step(3.0 / 40.0);
  for (int i = 0; i < 3; ++i)
    b.step(1.0 / 40.0);
  EXPECT_NEAR((a.state() - b.state()).norm(), 0.0, 1e-12);
  EXPECT_NEAR(a.tau(), 3.0 / 499.0, 1e-15);
}

// Integrating σ over a whole open-loop run at 1 kHz reproduces the belief: units, time scale and angular
// Jacobian are consistent. A wrong J_r, a missing factor 2 or body/base axes mixed up each miss by
// centimetres or degrees.
void check_sigma_reproduces_belief(OdeMethod method) {
  NodeModel model = make_test_model(5, 32, 3.0);
  model.method = method;
  NodeIntegrator node(model);
  const Pose start = test_start_pose();
  ASSERT_EQ(node.reset(test_start_features(), start), Status::ok);
  const double dt = 1e-3;
  const int steps = static_cast<int>(std::lround(499.0 / 40.0 / dt));  // τ from 0 to 1
  Pose integrated = start;
  double max_position_error = 0.0, max_angle_error = 0.0;
  NodeStep s;
  for (int k = 0; k < steps; ++k) {
    s = node.step(dt);
    ASSERT_EQ(s.status, Status::ok);
    integrated = integrate_base_twist(integrated, s.sigma_base, dt);
    max_position_error =
        std::max(max_position_error, (integrated.position - s.belief_base_T_ee.position).norm());
    max_angle_error =
        std::max(max_angle_error, rotation_distance(integrated.orientation, s.belief_base_T_ee.orientation));
  }
  EXPECT_NEAR(s.tau, 1.0, 1e-9);
  // The issue asks for 1e-4; the midpoint evaluation of σ gives ~1e-11 rad here (the start-of-step state
  // would give ~3e-6), so hold it to 1e-8.
  EXPECT_LT(max_position_error, 1e-8);  // metres
  EXPECT_LT(max_angle_error, 1e-8);     // radians
  // The motion is large enough for the check to mean something.
  EXPECT_GT((s.belief_base_T_ee.position - start.position).norm(), 0.05);
  EXPECT_GT(rotation_distance(s.belief_base_T_ee.orientation, start.orientation), 0.3);
}

TEST(NodeIntegrator, SigmaReproducesBeliefEuler) {
  check_sigma_reproduces_belief(OdeMethod::euler);
}
TEST(NodeIntegrator, SigmaReproducesBeliefRk4) {
  check_sigma_reproduces_belief(OdeMethod::rk4);
}

TEST(NodeIntegrator, Rk4StepIsTheClassicalFormula) {
  NodeModel model = make_test_model();
  model.method = OdeMethod::rk4;
  NodeIntegrator node(model);
  ASSERT_EQ(node.reset(test_start_features(), test_start_pose()), Status::ok);
  const StateVector x = node.state();
  const double h = 1.0 / 499.0;
  const StateVector k1 = node.rate(x);
  const StateVector k2 = node.rate(x + 0.5 * h * k1);
  const StateVector k3 = node.rate(x + 0.5 * h * k2);
  const StateVector k4 = node.rate(x + h * k3);
  node.step(1.0 / 40.0);
  EXPECT_NEAR((node.state() - (x + h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4))).norm(), 0.0, 1e-12);
}

TEST(NodeIntegrator, RejectsBadInputWithoutChangingTheBelief) {
  const NodeModel model = make_test_model();
  NodeIntegrator node(model);
  EXPECT_EQ(node.step(1e-3).status, Status::invalid_parameters);  // not reset yet
  EXPECT_EQ(node.reset(NodeFeatures(NAN, 1, 2, 3), test_start_pose()), Status::non_finite_input);
  Pose bad = test_start_pose();
  bad.orientation.coeffs() *= 2.0;
  EXPECT_EQ(node.reset(test_start_features(), bad), Status::invalid_parameters);
  EXPECT_FALSE(node.ready());
  ASSERT_EQ(node.reset(test_start_features(), test_start_pose()), Status::ok);
  const StateVector x = node.state();
  for (const double dt : {0.0, -1e-3, static_cast<double>(NAN), 65.0 / 40.0}) {
    const NodeStep s = node.step(dt);
    EXPECT_NE(s.status, Status::ok) << dt;
    EXPECT_EQ(s.sigma_base, Twist::Zero()) << dt;
    EXPECT_EQ(node.state(), x) << dt;
  }
  EXPECT_EQ(node.step(64.0 / 40.0).status, Status::ok);  // the longest accepted period
}

TEST(NodeIntegrator, NonFiniteNetworkOutputNeverLeaves) {
  NodeModel model = make_test_model();
  model.network.bias(2)[0] = std::numeric_limits<float>::infinity();
  NodeIntegrator node(model);
  ASSERT_EQ(node.reset(test_start_features(), test_start_pose()), Status::ok);
  const StateVector x = node.state();
  const NodeStep s = node.step(1e-3);
  EXPECT_EQ(s.status, Status::non_finite_output);
  EXPECT_EQ(s.sigma_base, Twist::Zero());
  EXPECT_EQ(node.state(), x);
  EXPECT_TRUE(s.belief_base_T_ee.position.allFinite());
}

}  // namespace
}  // namespace ildvs::node
