// Frame changes of twists between camera, end effector and base (core/frames.hpp).
#include "core/frames.hpp"

#include <gtest/gtest.h>

#include "core/so3.hpp"
#include "test_helpers.hpp"

namespace ildvs {
namespace {

Pose random_pose(test::Random& rng, double reach) {
  return {rng.matrix<3, 1>(-reach, reach), rng.any_rotation()};
}

TEST(Pose, ComposeAndInverseAreConsistent) {
  test::Random rng(40);
  for (int i = 0; i < 100; ++i) {
    const Pose a = random_pose(rng, 1.0);
    const Pose b = random_pose(rng, 1.0);
    const Eigen::Vector3d p = rng.matrix<3, 1>();
    EXPECT_TRUE(transform_point(compose(a, b), p).isApprox(transform_point(a, transform_point(b, p)), 1e-12));
    const Pose id = compose(a, inverse(a));
    EXPECT_LT(id.position.norm(), 1e-12);
    EXPECT_NEAR(angle_between_deg(id.orientation, Eigen::Quaterniond::Identity()), 0.0, 1e-6);
    EXPECT_TRUE((adjoint(inverse(a)) * adjoint(a)).isIdentity(1e-12));
  }
}

// The camera motion produced by commanding the end effector with camera_to_base(v) is the camera body twist
// v: checked by moving the end effector with that base twist and differentiating the camera's pose
// numerically.
TEST(TwistFrames, EndEffectorBaseTwistReproducesTheCameraBodyTwist) {
  test::Random rng(41);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose base_T_ee = random_pose(rng, 0.8);
    const Pose ee_T_cam = random_pose(rng, 0.15);
    const Twist v_cam = rng.matrix<6, 1>();
    const Twist v_base = camera_to_base(v_cam, ee_T_cam, base_T_ee.orientation);
    const double h = 1e-6;
    const Pose cam0 = compose(base_T_ee, ee_T_cam);
    const Pose plus = compose(integrate_base_twist(base_T_ee, v_base, h), ee_T_cam);
    const Pose minus = compose(integrate_base_twist(base_T_ee, v_base, -h), ee_T_cam);
    const Eigen::Vector3d linear = cam0.orientation.conjugate() * (plus.position - minus.position) / (2 * h);
    const Eigen::Vector3d angular = (rotation_vector(cam0.orientation.conjugate() * plus.orientation) -
                                     rotation_vector(cam0.orientation.conjugate() * minus.orientation)) /
                                    (2 * h);
    EXPECT_LT((linear - v_cam.head<3>()).norm(), 1e-6) << "trial " << trial;
    EXPECT_LT((angular - v_cam.tail<3>()).norm(), 1e-6) << "trial " << trial;
    // And back.
    EXPECT_LT((base_to_camera(v_base, ee_T_cam, base_T_ee.orientation) - v_cam).norm(), 1e-12);
  }
}

TEST(TwistFrames, ARotationAboutTheCameraMovesTheEndEffectorOriginSideways) {
  // Camera 10 cm ahead of the end effector along its z. Pitching the camera about its own origin (ω_y = 1
  // rad/s) swings the end-effector origin, 10 cm behind it, at ω × (0, 0, −0.1) = (−0.1, 0, 0) m/s.
  const Pose ee_T_cam{Eigen::Vector3d(0, 0, 0.1), Eigen::Quaterniond::Identity()};
  Twist pitch = Twist::Zero();
  pitch(4) = 1.0;
  const Twist v_ee = camera_to_ee(pitch, ee_T_cam);
  EXPECT_TRUE(v_ee.head<3>().isApprox(Eigen::Vector3d(-0.1, 0, 0), 1e-12));
  EXPECT_TRUE(v_ee.tail<3>().isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
}

TEST(IntegrateBaseTwist, TurnsAboutBaseAxesAndMovesTheOrigin) {
  const Pose start{Eigen::Vector3d(0.5, 0, 0.3),
                   Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()))};
  Twist v = Twist::Zero();
  v << 0.1, 0, 0, 0, 0, 0.5;
  const Pose end = integrate_base_twist(start, v, 2.0);
  EXPECT_TRUE(end.position.isApprox(Eigen::Vector3d(0.7, 0, 0.3), 1e-12));
  const Eigen::Quaterniond expected =
      Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ())) * start.orientation;
  EXPECT_NEAR(angle_between_deg(end.orientation, expected), 0.0, 1e-6);
}

}  // namespace
}  // namespace ildvs
