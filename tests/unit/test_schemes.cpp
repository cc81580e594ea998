// DVS, IIL and IL-DVS with the paper and full split of σ (DESIGN §3.4), through compute_scheme.
#include <gtest/gtest.h>

#include "core/box_features.hpp"
#include "core/frames.hpp"
#include "core/schemes.hpp"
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

TEST(Schemes, FullSplitKeepsTheNormRateAtMinusLambdaEta) {
  const SchemeParams p = params(Scheme::ildvs, SigmaSplit::full);
  const SchemeInput in = input(30.0);  // η ≈ 180 px > e1: pure large projection
  const SchemeOutput out = compute_scheme(in, p);
  ASSERT_EQ(out.status, Status::ok);
  ASSERT_EQ(out.law.branch, LawBranch::large_projection);
  EXPECT_NEAR(eta_rate(out, p, in), -p.law.lambda * out.law.eta, 1e-9 * out.law.eta);
  // σ went in as a camera twist, transformed with the hand-eye and the measured orientation.
  EXPECT_LT((out.sigma_camera - base_to_camera(in.sigma_base, p.ee_T_cam, in.base_R_ee)).norm(), 1e-12);
  // and the output is the same motion in both frames.
  EXPECT_LT((out.velocity_camera - base_to_camera(out.velocity_base, p.ee_T_cam, in.base_R_ee)).norm(),
            1e-12);
  const SchemeOutput dvs = compute_scheme(in, params(Scheme::dvs, SigmaSplit::full));
  EXPECT_GT((out.velocity_base - dvs.velocity_base).norm(), 1e-3);
}

TEST(Schemes, PaperSplitProjectsTheLinearPartAndSendsTheAngularPartToTheRobot) {
  const SchemeParams p = params(Scheme::ildvs, SigmaSplit::paper);
  const SchemeInput in = input(30.0);
  const SchemeOutput out = compute_scheme(in, p);
  ASSERT_EQ(out.status, Status::ok);
  // Reference: the full-split law with σ's angular part removed, plus the angular part added in base axes.
  SchemeInput linear_only = in;
  linear_only.sigma_base.tail<3>().setZero();
  const SchemeOutput projected = compute_scheme(linear_only, params(Scheme::ildvs, SigmaSplit::full));
  Twist expected = projected.velocity_base;
  expected.tail<3>() += in.sigma_base.tail<3>();
  EXPECT_LT((out.velocity_base - expected).norm(), 1e-12);
  // The projected σ has no angular part in base axes.
  EXPECT_LT((camera_to_base(out.sigma_camera, p.ee_T_cam, in.base_R_ee).tail<3>()).norm(), 1e-12);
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
