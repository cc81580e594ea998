// DVS, IIL and IL-DVS with the paper and full split of σ (docs/design.md §3.4), through compute_scheme.
#include "core/schemes.hpp"

#include <gtest/gtest.h>

#include "core/box_features.hpp"
#include "core/frames.hpp"
#include "test_helpers.hpp"

namespace ildvs {
namespace {

SchemeParams params(Scheme scheme, SigmaSplit split) {
  SchemeParams p;
  p.scheme = scheme;
  p.split = split;
  p.camera = test::test_camera();
  p.depth = DepthPolicy::constant(0.4);
  // A camera 10 cm ahead of the flange, turned: the frames must matter.
  p.ee_T_cam = {Eigen::Vector3d(0.05, 0.0, 0.1),
                Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()))};
  return p;
}

SchemeInput input(double error_scale) {
  SchemeInput in;
  in.desired = corner_features(Box{245, 165, 395, 315});
  in.features = in.desired;
  in.features += error_scale * (CornerFeatures() << 3, -1, 2, 4, -2, 1, 1, -3).finished();
  in.sigma_base << 0.02, -0.01, 0.03, 0.1, -0.2, 0.3;
  in.base_R_ee = Eigen::Quaterniond(Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 1, 0).normalized()));
  return in;
}

double eta_rate(const SchemeOutput& out, const SchemeParams& p, const SchemeInput& in) {
  const InteractionResult L = corner_interaction(in.features, p.camera, p.depth);
  return out.error.dot(L.L * out.velocity_camera) / out.error.norm();
}

TEST(Schemes, DvsIgnoresSigma) {
  const SchemeParams p = params(Scheme::dvs, SigmaSplit::full);
  SchemeInput in = input(30.0);
  const SchemeOutput a = compute_scheme(in, p);
  in.sigma_base.setZero();
  const SchemeOutput b = compute_scheme(in, p);
  ASSERT_EQ(a.status, Status::ok);
  EXPECT_LT((a.velocity_base - b.velocity_base).norm(), 1e-15);
  EXPECT_GT(a.velocity_base.norm(), 1e-3);
}

TEST(Schemes, IilPassesSigmaStraightThrough) {
  const SchemeInput in = input(30.0);
  const SchemeOutput out = compute_scheme(in, params(Scheme::iil, SigmaSplit::paper));
  ASSERT_EQ(out.status, Status::ok);
  EXPECT_EQ(out.velocity_base, in.sigma_base);
  EXPECT_NEAR(out.law.eta, (in.features - in.desired).norm(), 1e-12);
}

// Far from the goal (η ≈ 180 px > e1: pure large projection), with either split of σ: the error norm decays
// at −λη as the law promises, and the output is the same motion in both frames.
class LargeProjectionPhase : public ::testing::TestWithParam<SigmaSplit> {};

TEST_P(LargeProjectionPhase, KeepsTheNormRateAtMinusLambdaEtaInBothFrames) {
  const SchemeParams p = params(Scheme::ildvs, GetParam());
  const SchemeInput in = input(30.0);
  const SchemeOutput out = compute_scheme(in, p);
  ASSERT_EQ(out.status, Status::ok);
  ASSERT_EQ(out.law.branch, LawBranch::large_projection);
  EXPECT_NEAR(eta_rate(out, p, in), -p.law.lambda * out.law.eta, 1e-9 * out.law.eta);
  EXPECT_LT((out.velocity_camera - base_to_camera(out.velocity_base, p.ee_T_cam, in.base_R_ee)).norm(),
            1e-12);
}

INSTANTIATE_TEST_SUITE_P(Schemes, LargeProjectionPhase,
                         ::testing::Values(SigmaSplit::full, SigmaSplit::paper),
                         [](const ::testing::TestParamInfo<SigmaSplit>& split) {
                           return split.param == SigmaSplit::full ? "full" : "paper";
                         });

TEST(Schemes, FullSplitTransformsSigmaToTheCameraAndDiffersFromDvs) {
  const SchemeParams p = params(Scheme::ildvs, SigmaSplit::full);
  const SchemeInput in = input(30.0);  // large projection (LargeProjectionPhase)
  const SchemeOutput out = compute_scheme(in, p);
  ASSERT_EQ(out.status, Status::ok);
  // σ went in as a camera twist, transformed with the hand-eye and the measured orientation.
  EXPECT_LT((out.sigma_camera - base_to_camera(in.sigma_base, p.ee_T_cam, in.base_R_ee)).norm(), 1e-12);
  const SchemeOutput dvs = compute_scheme(in, params(Scheme::dvs, SigmaSplit::full));
  EXPECT_GT((out.velocity_base - dvs.velocity_base).norm(), 1e-3);
}

TEST(Schemes, PaperSplitSendsSigmasRotationAndCompensatesItsImageMotion) {
  const SchemeParams p = params(Scheme::ildvs, SigmaSplit::paper);
  const SchemeInput in = input(30.0);  // large projection (LargeProjectionPhase)
  const SchemeOutput out = compute_scheme(in, p);
  ASSERT_EQ(out.status, Status::ok);
  // The orientation is the NODE's: the commanded angular velocity is σ's, untouched.
  EXPECT_LT((out.velocity_base.tail<3>() - in.sigma_base.tail<3>()).norm(), 1e-12);
  // The translation compensates the image motion of that rotation (the norm still decays at λ:
  // LargeProjectionPhase); without the compensation (the authors drop the 6-D law's angular part) it would
  // not.
  SchemeOutput no_rotation = compute_scheme(
      [&] {
        SchemeInput i = in;
        i.sigma_base.tail<3>().setZero();
        return i;
      }(),
      p);
  no_rotation.velocity_camera.tail<3>() = out.velocity_camera.tail<3>();
  EXPECT_GT(std::abs(eta_rate(no_rotation, p, in) + p.law.lambda * out.law.eta), 0.1 * out.law.eta);
}

TEST(Schemes, PaperSplitKeepsSigmasRotationNearTheGoalWhereTheFullSplitLosesIt) {
  const SchemeInput in = input(1.0);  // η ≈ 6 px < e0: the classic law
  const SchemeOutput paper = compute_scheme(in, params(Scheme::ildvs, SigmaSplit::paper));
  const SchemeOutput full = compute_scheme(in, params(Scheme::ildvs, SigmaSplit::full));
  const SchemeOutput dvs = compute_scheme(in, params(Scheme::dvs, SigmaSplit::full));
  ASSERT_EQ(paper.law.branch, LawBranch::classic);
  EXPECT_LT((paper.velocity_base.tail<3>() - in.sigma_base.tail<3>()).norm(), 1e-12);
  EXPECT_LT((full.velocity_base - dvs.velocity_base).norm(), 1e-9);  // σ cut off entirely
  // The classic translation law: ė = −λe within the range of L_v (what translation can change).
  const SchemeParams p = params(Scheme::ildvs, SigmaSplit::paper);
  const InteractionResult L = corner_interaction(in.features, p.camera, p.depth);
  const Eigen::Matrix<double, 8, 3> Lv = L.L.leftCols<3>();
  const Eigen::Matrix<double, 8, 8> range = Lv * (Lv.transpose() * Lv).inverse() * Lv.transpose();
  const CornerFeatures rate = L.L * paper.velocity_camera;
  EXPECT_LT((range * rate + p.law.lambda * range * paper.error).norm(), 1e-9 * paper.error.norm());
}

TEST(Schemes, NearTheGoalTheClassicLawTakesOverAndSigmaFades) {
  const SchemeParams p = params(Scheme::ildvs, SigmaSplit::full);
  const SchemeInput in = input(1.0);  // η ≈ 6 px < e0
  const SchemeOutput out = compute_scheme(in, p);
  ASSERT_EQ(out.status, Status::ok);
  EXPECT_EQ(out.law.branch, LawBranch::classic);
  const SchemeOutput dvs = compute_scheme(in, params(Scheme::dvs, SigmaSplit::full));
  EXPECT_LT((out.velocity_base - dvs.velocity_base).norm(), 1e-9);  // 8 features, full rank: I − L⁺L = 0
}

TEST(Schemes, RejectBadInputsWithAStatusAndNoMotion) {
  const SchemeParams p = params(Scheme::ildvs, SigmaSplit::paper);
  SchemeInput nan_features = input(30.0);
  nan_features.features(1) = std::nan("");
  SchemeInput inf_sigma = input(30.0);
  inf_sigma.sigma_base(4) = std::numeric_limits<double>::infinity();
  SchemeInput bad_quaternion = input(30.0);
  bad_quaternion.base_R_ee.coeffs() << 0.0, 0.0, 0.0, 2.0;
  for (const SchemeInput& in : {nan_features, inf_sigma, bad_quaternion}) {
    for (Scheme s : {Scheme::dvs, Scheme::iil, Scheme::ildvs}) {
      const SchemeOutput out = compute_scheme(in, params(s, SigmaSplit::paper));
      EXPECT_EQ(out.status, Status::non_finite_input) << to_string(s);
      EXPECT_TRUE(out.velocity_base.isZero());
      EXPECT_TRUE(out.velocity_camera.isZero());
    }
  }
  SchemeParams zero_depth = p;
  zero_depth.depth = DepthPolicy::constant(0.0);
  const SchemeOutput out = compute_scheme(input(30.0), zero_depth);
  EXPECT_EQ(out.status, Status::bad_depth);
  EXPECT_TRUE(out.velocity_base.isZero());
}

}  // namespace
}  // namespace ildvs
