// Quaternion / SO(3) maps (docs/design.md §3.5): the half-angle Log/Exp, rotation vectors, the right
// Jacobian, ε.
#include "core/so3.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "test_helpers.hpp"

namespace ildvs {
namespace {

constexpr double kPi = std::numbers::pi;

double quat_distance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

TEST(QuatLog, IsTheHalfAngleVectorInTheCanonicalHemisphere) {
  // 90° about z: q = (cos 45°, 0, 0, sin 45°), Log = (0, 0, π/4).
  const Eigen::Quaterniond q(std::cos(kPi / 4), 0, 0, std::sin(kPi / 4));
  EXPECT_TRUE(quat_log(q).isApprox(Eigen::Vector3d(0, 0, kPi / 4), 1e-14));
  // −q is the same rotation: the same logarithm.
  EXPECT_TRUE(quat_log(Eigen::Quaterniond(-q.coeffs())).isApprox(Eigen::Vector3d(0, 0, kPi / 4), 1e-14));
  EXPECT_TRUE(rotation_vector(q).isApprox(Eigen::Vector3d(0, 0, kPi / 2), 1e-14));
  EXPECT_TRUE(quat_log(Eigen::Quaterniond::Identity()).isZero());
}

TEST(QuatLog, RoundTripsThroughExpForAnyRotation) {
  test::Random rng(30);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Quaterniond q = rng.any_rotation();
    const Eigen::Vector3d u = quat_log(q);
    EXPECT_LE(u.norm(), kPi / 2 + 1e-12);
    EXPECT_LT(quat_distance(quat_exp(u), q), 1e-12);
    EXPECT_GE(quat_exp(u).w(), -1e-15);
  }
  // And Log ∘ Exp is the identity inside the ball of radius π/2.
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d u = rng.uniform(0.0, kPi / 2 - 1e-6) * rng.direction();
    EXPECT_LT((quat_log(quat_exp(u)) - u).norm(), 1e-10);
  }
}

TEST(QuatLog, IsAccurateNearTheIdentityAndNearAHalfTurn) {
  for (double angle : {1e-15, 1e-9, 1e-5, kPi - 1e-6, kPi}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
    const Eigen::Quaterniond q(Eigen::AngleAxisd(angle, axis));
    EXPECT_NEAR(rotation_vector(q).norm(), angle, 1e-12 * std::max(1.0, angle)) << angle;
    if (angle < kPi) {
      EXPECT_LT((rotation_vector(q).normalized() - axis).norm(), 1e-9) << angle;
    }
  }
}

TEST(AlignHemisphere, KeepsSequencesContinuous) {
  const Eigen::Quaterniond ref(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond flipped(-ref.coeffs());
  EXPECT_GT(align_hemisphere(flipped, ref).dot(ref), 0.0);
  EXPECT_GT(align_hemisphere(ref, ref).dot(ref), 0.0);
  EXPECT_GE(canonical_hemisphere(flipped).w(), 0.0);
}

TEST(RightJacobian, MatchesFiniteDifferencesOfExp) {
  test::Random rng(31);
  for (int trial = 0; trial < 300; ++trial) {
    // Include tiny angles (Taylor branch) and angles up to nearly π.
    const double angle = trial < 20 ? rng.uniform(0.0, 1e-4) : rng.uniform(0.0, 3.0);
    const Eigen::Vector3d phi = angle * rng.direction();
    const Eigen::Matrix3d J = right_jacobian(phi);
    const Eigen::Quaterniond base = from_rotation_vector(phi);
    const double h = 1e-6;
    Eigen::Matrix3d fd;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d d = h * Eigen::Vector3d::Unit(k);
      // Exp(φ)⁻¹ Exp(φ + δ) ≈ Exp(J_r δ): central differences of its rotation vector.
      const Eigen::Vector3d plus = rotation_vector(base.conjugate() * from_rotation_vector(phi + d));
      const Eigen::Vector3d minus = rotation_vector(base.conjugate() * from_rotation_vector(phi - d));
      fd.col(k) = (plus - minus) / (2 * h);
    }
    EXPECT_LT((J - fd).norm(), 1e-7) << "angle " << angle;
  }
}

TEST(OrientationError, IsTheHalfAngleAndTheFullAngleInDegrees) {
  const Eigen::Quaterniond goal(Eigen::AngleAxisd(0.7, Eigen::Vector3d(0, 1, 1).normalized()));
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 3, Eigen::Vector3d::UnitX())) * goal;
  EXPECT_NEAR(orientation_error(q, goal), kPi / 6, 1e-12);
  EXPECT_NEAR(angle_between_deg(q, goal), 60.0, 1e-10);
  EXPECT_NEAR(angle_between_deg(Eigen::Quaterniond(-q.coeffs()), goal), 60.0, 1e-10);
  EXPECT_NEAR(angle_between_deg(goal, goal), 0.0, 1e-12);
}

TEST(MeanOrientation, IsTheMidpointOfTwoAndIgnoresTheSignOfEach) {
  const Eigen::Quaterniond a = from_rotation_vector(Eigen::Vector3d(0, 0, 0.2));
  const Eigen::Quaterniond b = from_rotation_vector(Eigen::Vector3d(0, 0, 0.8));
  const std::vector<Eigen::Quaterniond> two{a, Eigen::Quaterniond(-b.coeffs())};
  EXPECT_LT(quat_distance(mean_orientation(two), from_rotation_vector(Eigen::Vector3d(0, 0, 0.5))), 1e-12);
  EXPECT_LT(
      quat_distance(mean_orientation(std::vector<Eigen::Quaterniond>{}), Eigen::Quaterniond::Identity()),
      1e-15);
}

TEST(MeanOrientation, IsCloseToEveryMemberOfASpread) {
  // Random orientations within 30° of a centre: the mean is nearer the centre than the members are on
  // average.
  test::Random rng(31);
  const Eigen::Quaterniond centre = rng.any_rotation();
  std::vector<Eigen::Quaterniond> qs;
  double mean_spread = 0.0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Quaterniond q = centre * from_rotation_vector(rng.uniform(0.0, kPi / 6) * rng.direction());
    qs.push_back(i % 2 ? Eigen::Quaterniond(-q.coeffs()) : q);
    mean_spread += angle_between_deg(q, centre) / 200;
  }
  const Eigen::Quaterniond m = mean_orientation(qs);
  EXPECT_NEAR(m.norm(), 1.0, 1e-12);
  EXPECT_LT(angle_between_deg(m, centre), 0.25 * mean_spread);
}

}  // namespace
}  // namespace ildvs
