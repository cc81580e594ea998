// DH forward kinematics, Jacobian and damped-least-squares IK on the Franka Panda description.
#include <gtest/gtest.h>

#include <random>

#include "core/so3.hpp"
#include "kinematics/franka_panda.hpp"
#include "kinematics/ik.hpp"

namespace ildvs::kinematics {
namespace {

TEST(Kinematics, PandaZeroPoseFlange) {
  // All joints at zero: the flange sits 0.088 m in front of the base axis at 0.333+0.316+0.384−0.107 m,
  // pointing down (Franka documentation).
  const Pose p = forward_kinematics(franka_panda(), JointVector::Zero(7));
  EXPECT_NEAR(p.position.x(), 0.088, 1e-9);
  EXPECT_NEAR(p.position.y(), 0.0, 1e-9);
  EXPECT_NEAR(p.position.z(), 0.926, 1e-9);
  EXPECT_NEAR((p.orientation.toRotationMatrix() * Eigen::Vector3d::UnitZ()).z(), -1.0, 1e-9);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const KinematicChain c = franka_panda();
  for (const auto conv : {DhConvention::modified, DhConvention::standard}) {
    KinematicChain chain = c;
    chain.convention = conv;
    const JointVector q = franka_panda_ready();
    Jacobian jac;
    const Pose p0 = forward_kinematics(chain, q, jac);
    const double h = 1e-7;
    for (int i = 0; i < 7; ++i) {
      JointVector qh = q;
      qh(i) += h;
      const Pose ph = forward_kinematics(chain, qh);
      const Eigen::Vector3d v = (ph.position - p0.position) / h;
      const Eigen::Vector3d w = rotation_vector(ph.orientation * p0.orientation.conjugate()) / h;
      EXPECT_LT((v - jac.block<3, 1>(0, i)).norm(), 1e-5) << "joint " << i;
      EXPECT_LT((w - jac.block<3, 1>(3, i)).norm(), 1e-5) << "joint " << i;
    }
  }
}

JointVector random_within_limits(const KinematicChain& c, std::mt19937& rng, double margin) {
  JointVector q(c.dof());
  for (int i = 0; i < c.dof(); ++i) {
    std::uniform_real_distribution<double> u(c.joints[i].min + margin, c.joints[i].max - margin);
    q(i) = u(rng);
  }
  return q;
}

TEST(Kinematics, IkReachesRandomReachablePosesWithinLimits) {
  const KinematicChain c = franka_panda();
  std::mt19937 rng(7);
  IkParams params;
  params.max_iterations = 300;
  int converged = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const JointVector q_true = random_within_limits(c, rng, 0.05);
    const Pose target = forward_kinematics(c, q_true);
    // Seed a finite distance away (up to 0.4 rad per joint): the situation of a controller re-solving.
    JointVector seed = q_true;
    std::uniform_real_distribution<double> noise(-0.4, 0.4);
    for (int i = 0; i < 7; ++i)
      seed(i) += noise(rng);
    const IkResult r = solve_ik(c, target, seed, params);
    ASSERT_TRUE(within_limits(c, r.q)) << "trial " << t;
    const Pose reached = forward_kinematics(c, r.q);
    if ((reached.position - target.position).norm() < 1e-3 &&
        angle_between_deg(reached.orientation, target.orientation) < 0.1) {
      ++converged;
    }
  }
  EXPECT_EQ(converged, trials);
}

TEST(Kinematics, IkStopsAtJointLimitsInsteadOfViolatingThem) {
  const KinematicChain c = franka_panda();
  // Joint 4 of the Panda cannot pass −0.0698 rad: ask for a pose that needs q4 = 0 (stretched arm).
  JointVector q = franka_panda_ready();
  q(3) = 0.0;
  const Pose target = forward_kinematics(c, q);
  const IkResult r = solve_ik(c, target, franka_panda_ready(), IkParams{});
  EXPECT_TRUE(within_limits(c, r.q));
  EXPECT_LE(r.q(3), c.joints[3].max);
}

TEST(Kinematics, TrackingRespectsVelocityLimitsAndFollowsAPath) {
  const KinematicChain c = franka_panda();
  JointVector q = franka_panda_ready();
  const Pose start = forward_kinematics(c, q);
  const double dt = 1e-3;
  IkParams per_cycle{0.02, 8, 1e-6, 1e-6, 0.2};
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {  // 2 s of a 10 cm circle at 0.3 m/s
    const double t = k * dt;
    Pose target = start;
    target.position += Eigen::Vector3d(0.05 * (std::cos(6.0 * t) - 1.0), 0.05 * std::sin(6.0 * t), 0.0);
    const JointVector before = q;
    const IkResult r = track_ik(c, target, q, dt, per_cycle);
    q = r.q;
    for (int i = 0; i < 7; ++i)
      ASSERT_LE(std::abs(q(i) - before(i)), c.joints[i].max_velocity * dt + 1e-12);
    ASSERT_TRUE(within_limits(c, q));
    worst = std::max(worst, r.position_error);
  }
  EXPECT_LT(worst, 1e-4);
  // A jump of 0.5 m in one cycle cannot be followed: the joints move at their limits and the error is
  // reported.
  Pose far = forward_kinematics(c, q);
  far.position.z() -= 0.5;
  const IkResult r = track_ik(c, far, q, dt, per_cycle);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.position_error, 0.4);
}

TEST(Kinematics, ValidateNamesTheProblem) {
  KinematicChain c = franka_panda();
  EXPECT_EQ(validate(c), "");
  c.joints[4].max_velocity = 0;
  EXPECT_EQ(validate(c), "joint 5: max_velocity 0 must be positive");
  c.joints.clear();
  EXPECT_EQ(validate(c), "needs 1..8 joints, has 0");
}

}  // namespace
}  // namespace ildvs::kinematics
