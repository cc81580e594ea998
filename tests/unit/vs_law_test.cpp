// The primary-task laws of docs/design.md §3.3: the large-projection property, the projector, the switch, the
// guard.
#include "core/vs_law.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "test_helpers.hpp"

namespace ildvs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// dη/dt along a velocity v: L_η v with L_η = eᵀL/η.
double eta_rate(const CornerFeatures& e, const InteractionMatrix& L, const Twist& v) {
  return e.dot(L * v) / e.norm();
}

TEST(LargeProjectionLaw, NormDecaysAtExactlyRateLambdaWhateverSigma) {
  test::Random rng(1);
  for (int trial = 0; trial < 500; ++trial) {
    const CornerFeatures e = rng.matrix<8, 1>(-300, 300);
    const InteractionMatrix L = rng.matrix<8, 6>(-2000, 2000);
    const Twist sigma = rng.matrix<6, 1>(-1, 1);
    const double lambda = rng.uniform(0.1, 5.0);
    const Twist v = large_projection_law(e, L, sigma, lambda);
    EXPECT_NEAR(eta_rate(e, L, v), -lambda * e.norm(), 1e-9 * lambda * e.norm()) << "trial " << trial;
  }
}

TEST(LargeProjectionLaw, SigmaChangesTheVelocityButNotTheNormRate) {
  test::Random rng(2);
  const CornerFeatures e = rng.matrix<8, 1>(-100, 100);
  const InteractionMatrix L = rng.matrix<8, 6>(-500, 500);
  const Twist v0 = large_projection_law(e, L, Twist::Zero(), 0.5);
  const Twist v1 = large_projection_law(e, L, rng.matrix<6, 1>(), 0.5);
  EXPECT_GT((v1 - v0).norm(), 0.1);  // five of six directions of σ survive the projector
  EXPECT_NEAR(eta_rate(e, L, v0), eta_rate(e, L, v1), 1e-9 * e.norm());
}

TEST(LargeProjector, IsSymmetricIdempotentAndAnnihilatesTheTaskDirection) {
  test::Random rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const CornerFeatures e = rng.matrix<8, 1>(-300, 300);
    const InteractionMatrix L = rng.matrix<8, 6>(-2000, 2000);
    const Matrix6d P = large_projector(e, L);
    const Vector6d lte = L.transpose() * e;
    EXPECT_LT((P - P.transpose()).norm(), 1e-12);
    EXPECT_LT((P * P - P).norm(), 1e-12);
    EXPECT_LT((P * lte).norm(), 1e-12 * lte.norm());
    EXPECT_NEAR(P.trace(), 5.0, 1e-12);  // rank 5: one direction removed
  }
}

TEST(SwitchAlpha, IsContinuousAtBothThresholdsAndMonotone) {
  for (const auto& [e0, e1] : {std::pair{25.0, 50.0}, std::pair{0.0, 1.0}, std::pair{5.0, 500.0}}) {
    const double eps = 1e-9 * e1;
    EXPECT_EQ(switch_alpha(e0 - eps, e0, e1), 0.0);
    EXPECT_NEAR(switch_alpha(e0 + eps, e0, e1), 0.0, 1e-2);
    EXPECT_NEAR(switch_alpha(e1 - eps, e0, e1), 1.0, 1e-2);
    EXPECT_EQ(switch_alpha(e1 + eps, e0, e1), 1.0);
    EXPECT_NEAR(switch_alpha(0.5 * (e0 + e1), e0, e1), 0.5, 1e-12);
    double previous = -1.0;
    for (int i = 0; i <= 2000; ++i) {
      const double eta = (e1 + e0) * 1.5 * i / 2000.0;
      const double a = switch_alpha(eta, e0, e1);
      EXPECT_GE(a, previous) << "eta " << eta;
      EXPECT_GE(a, 0.0);
      EXPECT_LE(a, 1.0);
      previous = a;
    }
  }
}

TEST(ClassicLaw, MatchesTheSvdPseudoInverseAndIgnoresSigmaAtFullRank) {
  test::Random rng(4);
  const CornerFeatures e = rng.matrix<8, 1>(-100, 100);
  const InteractionMatrix L = rng.matrix<8, 6>(-500, 500);
  const Eigen::JacobiSVD<InteractionMatrix> svd(L, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Twist expected = -0.7 * svd.solve(e);
  EXPECT_LT((classic_law(e, L, Twist::Zero(), 0.7, 1e-7) - expected).norm(), 1e-10 * expected.norm());
  EXPECT_LT((classic_law(e, L, rng.matrix<6, 1>(), 0.7, 1e-7) - expected).norm(), 1e-10 * expected.norm());
}

TEST(ClassicLaw, PassesSigmaThroughTheNullSpaceOfARankDeficientMatrix) {
  test::Random rng(5);
  InteractionMatrix L = rng.matrix<8, 6>(-500, 500);
  L.col(5).setZero();  // ω_z does not move the features: a null direction
  const Twist sigma = rng.matrix<6, 1>();
  const Twist v = classic_law(CornerFeatures::Zero(), L, sigma, 0.5, 1e-7);
  EXPECT_NEAR(v(5), sigma(5), 1e-12);
  EXPECT_LT(v.head<5>().norm(), 1e-9);
}

LawParams params(double e0 = 25.0, double e1 = 50.0) {
  LawParams p;
  p.lambda = 0.5;
  p.e0_px = e0;
  p.e1_px = e1;
  return p;
}

TEST(PrimaryLaw, SelectsTheBranchByTheErrorNorm) {
  test::Random rng(6);
  const InteractionMatrix L = rng.matrix<8, 6>(-500, 500);
  const CornerFeatures dir = rng.matrix<8, 1>().normalized();
  const Twist sigma = rng.matrix<6, 1>();
  const LawResult small = primary_law(10.0 * dir, L, sigma, params());
  const LawResult mid = primary_law(37.5 * dir, L, sigma, params());
  const LawResult big = primary_law(80.0 * dir, L, sigma, params());
  EXPECT_EQ(small.branch, LawBranch::classic);
  EXPECT_EQ(mid.branch, LawBranch::blended);
  EXPECT_EQ(big.branch, LawBranch::large_projection);
  EXPECT_NEAR(small.eta, 10.0, 1e-12);
  EXPECT_EQ(small.alpha, 0.0);
  EXPECT_NEAR(mid.alpha, 0.5, 1e-12);
  EXPECT_EQ(big.alpha, 1.0);
  EXPECT_NEAR(big.g, (L.transpose() * (80.0 * dir)).squaredNorm(), 1e-6 * big.g);
  EXPECT_LT((big.velocity - large_projection_law(80.0 * dir, L, sigma, 0.5)).norm(), 1e-12);
  EXPECT_LT((small.velocity - classic_law(10.0 * dir, L, sigma, 0.5, 1e-7)).norm(), 1e-12);
  const Twist blend = 0.5 * large_projection_law(37.5 * dir, L, sigma, 0.5) +
                      0.5 * classic_law(37.5 * dir, L, sigma, 0.5, 1e-7);
  EXPECT_LT((mid.velocity - blend).norm(), 1e-12);
  // The classic-only law ignores the switch.
  LawParams classic = params();
  classic.primary = PrimaryLaw::classic;
  EXPECT_EQ(primary_law(80.0 * dir, L, sigma, classic).branch, LawBranch::classic);
}

TEST(PrimaryLaw, IsFiniteAtZeroError) {
  test::Random rng(7);
  const InteractionMatrix L = rng.matrix<8, 6>(-500, 500);
  const LawResult r = primary_law(CornerFeatures::Zero(), L, rng.matrix<6, 1>(), params(0.0, 1.0));
  EXPECT_EQ(r.status, Status::ok);
  EXPECT_TRUE(r.velocity.allFinite());
  EXPECT_TRUE(r.guard_active);
  EXPECT_EQ(r.branch, LawBranch::classic);
  EXPECT_LT(r.velocity.norm(), 1e-9);  // e = 0, full rank: nothing to do
}

TEST(PrimaryLaw, FallsBackToTheClassicLawForAnErrorInTheKernelOfLTransposed) {
  test::Random rng(8);
  const InteractionMatrix L = rng.matrix<8, 6>(-500, 500);
  // A vector orthogonal to the column space of L: Lᵀe = 0 exactly up to rounding.
  const Eigen::JacobiSVD<InteractionMatrix> svd(L, Eigen::ComputeFullU);
  const CornerFeatures e = 100.0 * svd.matrixU().col(7);
  ASSERT_LT((L.transpose() * e).norm(), 1e-8);
  const LawResult r = primary_law(e, L, rng.matrix<6, 1>(), params());
  EXPECT_EQ(r.status, Status::ok);
  EXPECT_TRUE(r.guard_active);
  EXPECT_EQ(r.branch, LawBranch::classic);
  EXPECT_TRUE(r.velocity.allFinite());
  EXPECT_LT(r.velocity.norm(), 1e-6);  // L⁺e = 0 for e ⟂ range(L), σ in the (empty) null space
}

TEST(PrimaryLaw, StaysFiniteForNearlySingularMatrices) {
  test::Random rng(9);
  for (double scale : {1e-6, 1e-12, 1e-200, 0.0}) {
    InteractionMatrix L = rng.matrix<8, 6>(-500, 500);
    L.col(2) = L.col(0) + scale * rng.matrix<8, 1>();  // two nearly dependent columns
    for (double eta : {5.0, 37.0, 200.0}) {
      const LawResult r = primary_law(eta * rng.matrix<8, 1>().normalized(), L, rng.matrix<6, 1>(), params());
      EXPECT_EQ(r.status, Status::ok) << "scale " << scale;
      EXPECT_TRUE(r.velocity.allFinite()) << "scale " << scale << " eta " << eta;
    }
  }
  const LawResult zero = primary_law(rng.matrix<8, 1>(), InteractionMatrix::Zero(), Twist::Zero(), params());
  EXPECT_EQ(zero.status, Status::ok);
  EXPECT_TRUE(zero.velocity.isZero());
}

TEST(PrimaryLaw, RejectsNonFiniteInputsWithAStatusAndAZeroVelocity) {
  test::Random rng(10);
  const CornerFeatures e = rng.matrix<8, 1>(-100, 100);
  const InteractionMatrix L = rng.matrix<8, 6>(-500, 500);
  const Twist sigma = rng.matrix<6, 1>();
  for (double bad : {kNaN, kInf, -kInf}) {
    CornerFeatures be = e;
    be(3) = bad;
    InteractionMatrix bl = L;
    bl(4, 2) = bad;
    Twist bs = sigma;
    bs(5) = bad;
    for (const LawResult& r : {primary_law(be, L, sigma, params()), primary_law(e, bl, sigma, params()),
                               primary_law(e, L, bs, params())}) {
      EXPECT_EQ(r.status, Status::non_finite_input);
      EXPECT_TRUE(r.velocity.isZero());
      EXPECT_TRUE(std::isfinite(r.eta) && std::isfinite(r.alpha) && std::isfinite(r.g));
    }
  }
}

TEST(PrimaryLaw, RejectsInvalidParameters) {
  test::Random rng(11);
  const CornerFeatures e = rng.matrix<8, 1>(-100, 100);
  const InteractionMatrix L = rng.matrix<8, 6>(-500, 500);
  std::vector<LawParams> bad(6, params());
  bad[0].lambda = 0.0;
  bad[1].lambda = kNaN;
  bad[2].e0_px = 50.0;  // e0 == e1
  bad[3].e0_px = -1.0;
  bad[4].guard_ratio = 0.0;
  bad[5].pinv_tolerance = 2.0;
  for (const auto& p : bad) {
    const LawResult r = primary_law(e, L, Twist::Zero(), p);
    EXPECT_EQ(r.status, Status::invalid_parameters);
    EXPECT_TRUE(r.velocity.isZero());
  }
}

}  // namespace
}  // namespace ildvs

namespace ildvs {
namespace {

// ė of the camera twist (v, ω) through L.
CornerFeatures feature_rate(const InteractionMatrix& L, const Twist& v) {
  return L * v;
}

TEST(TranslationLaw, LargeProjectionDecaysTheNormAtLambdaWhateverTheImposedRotation) {
  test::Random rng(21);
  LawParams p;
  p.lambda = 0.7;
  for (int trial = 0; trial < 300; ++trial) {
    const CornerFeatures e = rng.matrix<8, 1>(-300, 300);  // η ≫ e1: large projection only
    const InteractionMatrix L = rng.matrix<8, 6>(-2000, 2000);
    const Eigen::Vector3d sigma_v = rng.matrix<3, 1>(-0.2, 0.2);
    const Eigen::Vector3d omega = rng.matrix<3, 1>(-0.5, 0.5);
    const LawResult r = translation_law(e, L, sigma_v, omega, p);
    ASSERT_EQ(r.status, Status::ok);
    ASSERT_EQ(r.branch, LawBranch::large_projection);
    EXPECT_EQ(r.velocity.tail<3>(), omega);  // the rotation goes through untouched
    EXPECT_NEAR(e.dot(feature_rate(L, r.velocity)) / e.norm(), -p.lambda * e.norm(), 1e-9 * e.norm())
        << trial;
  }
}

TEST(TranslationLaw, SigmaMovesTheTranslationOnlyAlongTheNormsLevelSet) {
  test::Random rng(22);
  const CornerFeatures e = rng.matrix<8, 1>(-100, 100);
  const InteractionMatrix L = rng.matrix<8, 6>(-500, 500);
  const Eigen::Vector3d omega(0.1, -0.2, 0.05);
  const LawResult a = translation_law(e, L, Eigen::Vector3d::Zero(), omega, {});
  const LawResult b = translation_law(e, L, Eigen::Vector3d(0.05, -0.02, 0.03), omega, {});
  EXPECT_GT((b.velocity - a.velocity).norm(), 1e-3);  // two of σ's three directions survive
  // The difference is orthogonal to L_vᵀe: it does not change η.
  const Eigen::Vector3d grad = L.leftCols<3>().transpose() * e;
  EXPECT_NEAR((b.velocity - a.velocity).head<3>().dot(grad), 0.0, 1e-9 * grad.norm());
}

TEST(TranslationLaw, ClassicBranchDrivesTheErrorWithinTheTranslationsRange) {
  test::Random rng(23);
  for (int trial = 0; trial < 100; ++trial) {
    const CornerFeatures e = rng.matrix<8, 1>(-2, 2);  // η < e0: classic
    const InteractionMatrix L = rng.matrix<8, 6>(-2000, 2000);
    const Eigen::Vector3d omega = rng.matrix<3, 1>(-0.3, 0.3);
    LawParams p;
    const LawResult r = translation_law(e, L, rng.matrix<3, 1>(), omega, p);
    ASSERT_EQ(r.branch, LawBranch::classic);
    const Eigen::Matrix<double, 8, 3> Lv = L.leftCols<3>();
    const Eigen::Matrix<double, 8, 8> range = Lv * (Lv.transpose() * Lv).inverse() * Lv.transpose();
    EXPECT_LT((range * (feature_rate(L, r.velocity) + p.lambda * e)).norm(), 1e-8 * (1.0 + e.norm()))
        << trial;
  }
}

TEST(TranslationLaw, IsContinuousThroughTheSwitchAndGuardedAtTheGoal) {
  test::Random rng(24);
  const InteractionMatrix L = rng.matrix<8, 6>(-800, 800);
  const CornerFeatures dir = rng.matrix<8, 1>(-1, 1).normalized();
  const Eigen::Vector3d sigma_v(0.01, 0.02, -0.01), omega(0.05, 0.0, -0.1);
  const LawParams p;
  for (const double eta : {p.e0_px, p.e1_px}) {
    const LawResult below = translation_law((eta - 1e-7) * dir, L, sigma_v, omega, p);
    const LawResult above = translation_law((eta + 1e-7) * dir, L, sigma_v, omega, p);
    // The paper's logistic is 1/(1 + e⁶) ≈ 0.25 % rather than 0 at e0 (and as far from 1 at e1): the law
    // steps by that share of the difference between its branches, no more.
    EXPECT_LT((below.velocity - above.velocity).norm(), 0.005 * (below.velocity.norm() + 1e-3))
        << eta << " px";
  }
  const LawResult zero = translation_law(CornerFeatures::Zero(), L, sigma_v, omega, p);
  EXPECT_EQ(zero.status, Status::ok);
  EXPECT_TRUE(zero.guard_active);
  EXPECT_TRUE(zero.velocity.allFinite());
}

TEST(TranslationLaw, RejectsNonFiniteInputsWithAZeroVelocity) {
  const InteractionMatrix L = InteractionMatrix::Constant(100.0);
  const CornerFeatures e = CornerFeatures::Constant(30.0);
  for (int which = 0; which < 3; ++which) {
    Eigen::Vector3d sigma_v = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
    CornerFeatures ee = e;
    if (which == 0) ee(2) = kNaN;
    if (which == 1) sigma_v(1) = kInf;
    if (which == 2) omega(0) = kNaN;
    const LawResult r = translation_law(ee, L, sigma_v, omega, {});
    EXPECT_EQ(r.status, Status::non_finite_input) << which;
    EXPECT_TRUE(r.velocity.isZero());
  }
}

}  // namespace
}  // namespace ildvs

namespace ildvs {
namespace {

TEST(TranslationLaw, TheHiddenVelocityActsOnlyWhereTheClassicLawLeavesTranslationFree) {
  test::Random rng(25);
  InteractionMatrix L = rng.matrix<8, 6>(-800, 800);
  // Two translation columns' worth of information: the third direction is invisible to the features.
  const Eigen::Vector3d invisible = Eigen::Vector3d(1, 2, -1).normalized();
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d row = L.block<1, 3>(i, 0).transpose();
    L.block<1, 3>(i, 0) = (row - row.dot(invisible) * invisible).transpose();
  }
  const Eigen::Vector3d hidden(0.05, -0.02, 0.04), omega(0.0, 0.1, 0.0);
  const LawParams p;
  // Near the goal: the hidden velocity moves the camera along the invisible direction, and nothing the
  // features see changes.
  const CornerFeatures small = rng.matrix<8, 1>(-2, 2);
  const LawResult a = translation_law(small, L, Eigen::Vector3d::Zero(), omega, p);
  const LawResult b = translation_law(small, L, Eigen::Vector3d::Zero(), omega, p, hidden);
  EXPECT_NEAR((b.velocity - a.velocity).head<3>().dot(invisible), hidden.dot(invisible), 1e-9);
  EXPECT_LT((L * (b.velocity - a.velocity)).norm(), 1e-6);
  // Far from it, the large projection ignores it.
  const CornerFeatures large = rng.matrix<8, 1>(-300, 300);
  EXPECT_LT((translation_law(large, L, Eigen::Vector3d::Zero(), omega, p, hidden).velocity -
             translation_law(large, L, Eigen::Vector3d::Zero(), omega, p).velocity)
                .norm(),
            1e-12);
}

}  // namespace
}  // namespace ildvs
