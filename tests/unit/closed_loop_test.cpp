// Closed loop on four 3-D points (shared/sim): both primary laws converge from random poses within 30 cm and
// 40° of the goal in 10 s at 1 kHz, and a secondary task changes the path without spoiling convergence.
#include <gtest/gtest.h>

#include <numbers>

#include "core/frames.hpp"
#include "sim/point_servo.hpp"
#include "test_helpers.hpp"

namespace ildvs {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

sim::PointServoConfig config(PrimaryLaw law, Scheme scheme, const Pose& start_offset) {
  sim::PointServoConfig cfg;
  cfg.scheme.scheme = scheme;
  cfg.scheme.split = SigmaSplit::full;
  cfg.scheme.law.primary = law;
  cfg.scheme.law.lambda = 1.0;
  cfg.scheme.camera = {600.0, 600.0, 320.0, 240.0, 640, 480};
  cfg.scheme.depth = DepthPolicy::from_object_size(0.10);
  cfg.goal_world_T_cam.position = Eigen::Vector3d(0, 0, -0.5);
  cfg.start_world_T_cam = compose(cfg.goal_world_T_cam, start_offset);
  cfg.rate_hz = 1000.0;
  cfg.duration_s = 10.0;
  return cfg;
}

// Random start offsets: up to 30 cm away and 40° turned from the goal.
std::vector<Pose> start_offsets(int count) {
  test::Random rng(60);
  std::vector<Pose> out;
  for (int i = 0; i < count; ++i) {
    out.push_back({rng.uniform(0.05, 0.30) * rng.direction(), rng.rotation(40.0 * kDeg)});
  }
  return out;
}

double max_path_distance(const sim::PointServoResult& a, const sim::PointServoResult& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < std::min(a.trace.size(), b.trace.size()); ++i) {
    d = std::max(d, (a.trace[i].world_T_cam.position - b.trace[i].world_T_cam.position).norm());
  }
  return d;
}

class ClosedLoop : public ::testing::TestWithParam<PrimaryLaw> {};

TEST_P(ClosedLoop, ConvergesFromRandomPosesWithin30cmAnd40Degrees) {
  int index = 0;
  for (const Pose& offset : start_offsets(12)) {
    const auto cfg = config(GetParam(), Scheme::dvs, offset);
    const sim::PointServoResult r = sim::simulate_point_servo(cfg);
    ASSERT_EQ(r.status, Status::ok) << "start " << index;
    EXPECT_LT(r.final_eta, 0.5) << "start " << index << ": " << 100 * offset.position.norm() << " cm";
    // Converged in the image means back at the goal pose for four points.
    EXPECT_LT((r.trace.back().world_T_cam.position - cfg.goal_world_T_cam.position).norm(), 1e-3);
    ++index;
  }
}

INSTANTIATE_TEST_SUITE_P(Laws, ClosedLoop, ::testing::Values(PrimaryLaw::classic, PrimaryLaw::switched),
                         [](const auto& law) {
                           return law.param == PrimaryLaw::classic ? "Classic" : "Switched";
                         });

TEST(ClosedLoopWithSigma, StillConvergesAndSigmaChangesThePath) {
  Twist sigma_camera;
  sigma_camera << 0.05, -0.04, 0.02, 0.0, 0.0, 0.1;
  int index = 0;
  for (const Pose& offset : start_offsets(6)) {
    const auto dvs_cfg = config(PrimaryLaw::switched, Scheme::dvs, offset);
    const auto il_cfg = config(PrimaryLaw::switched, Scheme::ildvs, offset);
    const auto sigma = [&](double, const Pose& p) { return ee_to_base(sigma_camera, p.orientation); };
    const sim::PointServoResult without = sim::simulate_point_servo(dvs_cfg);
    const sim::PointServoResult with = sim::simulate_point_servo(il_cfg, sigma);
    ASSERT_EQ(with.status, Status::ok);
    EXPECT_LT(with.final_eta, 0.5) << "start " << index;
    EXPECT_GT(max_path_distance(with, without), 0.01) << "start " << index << ": σ did not change the path";
    // While the large projection is active the norm still decays as e^(−λt): same η at t = 0.5 s.
    EXPECT_NEAR(with.trace[50].eta, without.trace[50].eta, 0.02 * without.trace[50].eta) << "start " << index;
    ++index;
  }
}

}  // namespace
}  // namespace ildvs
