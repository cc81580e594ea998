// Levenberg–Marquardt on problems with known minima, and the scene fit recovering a known object and hand-eye
// from boxes seen along demonstration-like approaches.
#include <gtest/gtest.h>

#include <cmath>

#include "core/frames.hpp"
#include "core/so3.hpp"
#include "sim/least_squares.hpp"
#include "sim/scene_fit.hpp"
#include "sim_views.hpp"
#include "test_helpers.hpp"

namespace ildvs::sim {
namespace {

TEST(LeastSquares, RosenbrockReachesItsMinimum) {
  const auto r = [](const Eigen::VectorXd& x) {
    Eigen::VectorXd out(2);
    out << 10.0 * (x[1] - x[0] * x[0]), 1.0 - x[0];
    return out;
  };
  const auto fit = levenberg_marquardt(r, Eigen::Vector2d(-1.2, 1.0), Eigen::Vector2d(1.0, 1.0));
  EXPECT_TRUE(fit.converged);
  EXPECT_NEAR(fit.x[0], 1.0, 1e-6);
  EXPECT_NEAR(fit.x[1], 1.0, 1e-6);
  EXPECT_LT(fit.cost, 1e-12);
}

TEST(LeastSquares, ExponentialFromExactData) {
  // y = a·exp(b·t) + c sampled without noise: the parameters come back.
  const double a = 2.0, b = -1.3, c = 0.5;
  const auto r = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd out(20);
    for (int i = 0; i < 20; ++i) {
      const double t = 0.1 * i;
      out[i] = x[0] * std::exp(x[1] * t) + x[2] - (a * std::exp(b * t) + c);
    }
    return out;
  };
  const auto fit = levenberg_marquardt(r, Eigen::Vector3d(1.0, -0.5, 0.0), Eigen::Vector3d(1.0, 1.0, 1.0));
  EXPECT_NEAR(fit.x[0], a, 1e-6);
  EXPECT_NEAR(fit.x[1], b, 1e-6);
  EXPECT_NEAR(fit.x[2], c, 1e-6);
}

TEST(LeastSquares, RejectsBadScale) {
  const auto r = [](const Eigen::VectorXd& x) { return x; };
  EXPECT_THROW(levenberg_marquardt(r, Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 0)), std::invalid_argument);
}

const CameraIntrinsics kCamera{600.0, 600.0, 320.0, 240.0, 640, 480};

struct Truth {
  Scene scene;
  Pose ee_T_cam;
};

// A mouse-like task: a box on the table, a camera turned 90° about the flange axis and offset from it.
Truth mouse_truth() {
  Truth t;
  t.scene.object.shape = ObjectShape::box;
  t.scene.object.size_m = Eigen::Vector3d(0.10, 0.046, 0.04);
  t.scene.object.position_m = Eigen::Vector2d(0.52, -0.355);
  t.scene.object.yaw_rad = 1.2;
  t.ee_T_cam.position = Eigen::Vector3d(0.08, -0.04, -0.06);
  t.ee_T_cam.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2 + 0.01, Eigen::Vector3d::UnitZ())) *
                           Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()));
  return t;
}

// Four approaches from different starts to above the object, each camera looking at (near) the object, with
// a roll that turns by 90° on the way, as in the mouse demonstrations. Boxes as a detector would see them.
std::vector<ViewSample> views(const Truth& t, double noise_px, unsigned seed) {
  test::Random rng(seed);
  std::vector<ViewSample> out;
  const Eigen::Vector3d object(t.scene.object.position_m.x(), t.scene.object.position_m.y(), 0.02);
  for (int demo = 0; demo < 4; ++demo) {  // 4 demonstrations × 21 views
    const Eigen::Vector3d start = object + Eigen::Vector3d(-0.15 + 0.03 * demo, -0.12, 0.45 - 0.03 * demo);
    const Eigen::Vector3d end = object + Eigen::Vector3d(0.01 * demo, 0.0, 0.30);
    for (int k = 0; k <= 20; ++k) {
      const double s = k / 20.0;
      const Eigen::Vector3d eye = (1 - s) * start + s * end;
      const Eigen::Vector3d aim = object + Eigen::Vector3d(0.02 * std::sin(3 * s + demo), 0.01 * demo, 0.0);
      const Pose base_T_cam = test::look_at(eye, aim, 0.3 + (M_PI / 2) * s);
      ViewSample v;
      v.base_T_ee = compose(base_T_cam, inverse(t.ee_T_cam));
      v.box_px = *clip_to_image(*silhouette_box(t.scene, kCamera, base_T_cam), kCamera);
      v.box_px.u_min += rng.uniform(-noise_px, noise_px);
      v.box_px.v_min += rng.uniform(-noise_px, noise_px);
      v.box_px.u_max += rng.uniform(-noise_px, noise_px);
      v.box_px.v_max += rng.uniform(-noise_px, noise_px);
      v.demo = demo;
      out.push_back(v);
    }
  }
  return out;
}

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

// The box's yaw is defined modulo π.
double yaw_error(double a, double b) {
  return std::abs(std::remainder(a - b, M_PI));
}

TEST(SceneFit, NearestPointToRaysThroughAKnownPoint) {
  const Truth t = mouse_truth();
  auto samples = views(t, 0.0, 1);
  // Replace each box by a tiny box centred on the projection of one known point.
  const Eigen::Vector3d p(0.5, -0.3, 0.03);
  for (auto& s : samples) {
    const Pose base_T_cam = compose(s.base_T_ee, t.ee_T_cam);
    const auto px = project(kCamera, transform_point(inverse(base_T_cam), p));
    ASSERT_TRUE(px);
    s.box_px = {px->x() - 1, px->y() - 1, px->x() + 1, px->y() + 1};
  }
  EXPECT_LT((nearest_point_to_box_rays(samples, kCamera, t.ee_T_cam) - p).norm(), 1e-9);
}

TEST(SceneFit, RecoversObjectAndHandEyeFromExactBoxes) {
  const Truth t = mouse_truth();
  SceneFitOptions o;
  o.camera = kCamera;
  o.object_height_m = t.scene.object.size_m.z();
  const SceneFitResult fit = fit_scene(views(t, 0.0, 1), o);
  EXPECT_LT(fit.rms_px, 0.05);
  EXPECT_LT((fit.object.position_m - t.scene.object.position_m).norm(), 1e-3);
  EXPECT_LT((fit.object.size_m - t.scene.object.size_m).norm(), 1e-3);
  EXPECT_LT(yaw_error(fit.object.yaw_rad, t.scene.object.yaw_rad), 0.01);
  EXPECT_LT((fit.ee_T_cam.position - t.ee_T_cam.position).norm(), 2e-3);
  EXPECT_LT(angle_between(fit.ee_T_cam.orientation, t.ee_T_cam.orientation), 0.005);
}

TEST(SceneFit, NoisyBoxesGiveResidualsAtTheNoiseLevel) {
  // Uniform ±2 px noise has an rms of 2/√3 = 1.15 px: the fit explains everything else.
  const Truth t = mouse_truth();
  SceneFitOptions o;
  o.camera = kCamera;
  o.object_height_m = t.scene.object.size_m.z();
  const SceneFitResult fit = fit_scene(views(t, 2.0, 3), o);
  EXPECT_LT(fit.rms_px, 1.25);
  EXPECT_GT(fit.rms_px, 0.9);
  EXPECT_LT((fit.object.position_m - t.scene.object.position_m).norm(), 0.01);
  EXPECT_LT(angle_between(fit.ee_T_cam.orientation, t.ee_T_cam.orientation), 0.05);
}

TEST(SceneFit, Cylinder) {
  Truth t = mouse_truth();
  t.scene.object.shape = ObjectShape::cylinder;
  t.scene.object.size_m = Eigen::Vector3d(0.08, 0.08, 0.10);
  SceneFitOptions o;
  o.camera = kCamera;
  o.shape = ObjectShape::cylinder;
  o.object_height_m = 0.10;
  const SceneFitResult fit = fit_scene(views(t, 0.0, 1), o);
  EXPECT_LT(fit.rms_px, 0.05);
  EXPECT_LT((fit.object.position_m - t.scene.object.position_m).norm(), 1e-3);
  EXPECT_NEAR(fit.object.size_m.x(), 0.08, 1e-3);
}

TEST(SceneFit, RejectsEmptyInput) {
  SceneFitOptions o;
  o.camera = kCamera;
  EXPECT_THROW(fit_scene({}, o), std::invalid_argument);
  o.camera.fx = 0;
  EXPECT_THROW(fit_scene(views(mouse_truth(), 0.0, 1), o), std::invalid_argument);
}

}  // namespace
}  // namespace ildvs::sim
