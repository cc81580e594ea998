// Levenberg–Marquardt on problems with known minima, and the scene fit recovering known objects and one
// hand-eye from boxes seen along demonstration-like approaches (a mouse-like box seen from above, a cup with
// a handle seen from the side to above), and the per-demo, per-quarter residual report.
#include "sim/scene_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/frames.hpp"
#include "core/so3.hpp"
#include "sim/fit_report.hpp"
#include "sim/least_squares.hpp"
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

TEST(LeastSquares, CallersJacobianIsUsed) {
  // A wrong Jacobian (the right one times −1) points uphill: no step is accepted and x stays.
  const auto r = [](const Eigen::VectorXd& x) { return Eigen::VectorXd(x.array() - 3.0); };
  const JacobianFunction right = [](const Eigen::VectorXd& x, const Eigen::VectorXd&) {
    return Eigen::MatrixXd::Identity(x.size(), x.size());
  };
  const JacobianFunction wrong = [](const Eigen::VectorXd& x, const Eigen::VectorXd&) {
    return Eigen::MatrixXd(-Eigen::MatrixXd::Identity(x.size(), x.size()));
  };
  const Eigen::VectorXd x0 = Eigen::Vector2d(0.0, 1.0), scale = Eigen::Vector2d(1.0, 1.0);
  EXPECT_NEAR(levenberg_marquardt(r, right, x0, scale).x[0], 3.0, 1e-9);
  EXPECT_EQ(levenberg_marquardt(r, wrong, x0, scale).x, x0);
}

TEST(LeastSquares, RejectsBadScale) {
  const auto r = [](const Eigen::VectorXd& x) { return x; };
  EXPECT_THROW(levenberg_marquardt(r, Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 0)), std::invalid_argument);
}

// The authors' intrinsics: the fit must not depend on a centred principal point or equal focal lengths.
const CameraIntrinsics kCamera{609.18, 611.49, 315.01, 246.18, 640, 480};

// A camera turned about 90° about the flange axis and offset from it, as on the real robot.
Pose true_hand_eye() {
  return {Eigen::Vector3d(0.075, -0.027, -0.088),
          Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2 + 0.01, Eigen::Vector3d::UnitZ())) *
              Eigen::Quaterniond(Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitX()))};
}

SceneObject mouse_object() {
  SceneObject o;
  o.shape = ObjectShape::box;
  o.size_m = Eigen::Vector3d(0.10, 0.046, 0.04);
  o.position_m = Eigen::Vector2d(0.52, -0.355);
  o.yaw_rad = 1.2;
  return o;
}

SceneObject cup_object() {
  SceneObject o;
  o.shape = ObjectShape::cup;
  o.size_m = Eigen::Vector3d(0.09, 0.09, 0.095);
  o.position_m = Eigen::Vector2d(0.47, 0.0);
  o.yaw_rad = 2.5;
  o.cup.bottom_diameter_m = 0.065;
  o.cup.rim_width_m = 0.004;
  o.cup.floor_m = 0.008;
  o.cup.handle = CupHandle{0.02, 0.075, 0.025, 0.012};
  return o;
}

Scene scene_with(const SceneObject& object, double table_height) {
  Scene s;
  s.object = object;
  s.table.height_m = table_height;
  return s;
}

// The box a perfect detector reports, with uniform noise of ±noise_px per coordinate.
ViewSample view(const Scene& scene, const Pose& ee_T_cam, const Pose& base_T_cam, int demo, int step,
                double noise_px, test::Random& rng) {
  ViewSample v;
  v.base_T_ee = compose(base_T_cam, inverse(ee_T_cam));
  v.box_px = *visible_box(scene, kCamera, base_T_cam);
  v.box_px.u_min += rng.uniform(-noise_px, noise_px);
  v.box_px.v_min += rng.uniform(-noise_px, noise_px);
  v.box_px.u_max += rng.uniform(-noise_px, noise_px);
  v.box_px.v_max += rng.uniform(-noise_px, noise_px);
  v.demo = demo;
  v.step = step;
  return v;
}

// Four approaches from different starts to above the object, each camera looking at (near) the object, with
// a roll that turns by 90° on the way, as in the mouse demonstrations.
std::vector<ViewSample> mouse_views(const Scene& scene, const Pose& ee_T_cam, double noise_px,
                                    unsigned seed) {
  test::Random rng(seed);
  std::vector<ViewSample> out;
  const Eigen::Vector3d object(scene.object.position_m.x(), scene.object.position_m.y(),
                               scene.table.height_m + 0.02);
  for (int demo = 0; demo < 4; ++demo) {  // 4 demonstrations × 21 views
    const Eigen::Vector3d start = object + Eigen::Vector3d(-0.15 + 0.03 * demo, -0.12, 0.45 - 0.03 * demo);
    const Eigen::Vector3d end = object + Eigen::Vector3d(0.01 * demo, 0.0, 0.30);
    for (int k = 0; k <= 20; ++k) {
      const double s = k / 20.0;
      const Eigen::Vector3d eye = (1 - s) * start + s * end;
      const Eigen::Vector3d aim = object + Eigen::Vector3d(0.02 * std::sin(3 * s + demo), 0.01 * demo, 0.0);
      out.push_back(
          view(scene, ee_T_cam, test::look_at(eye, aim, 0.3 + (M_PI / 2) * s), demo, 25 * k, noise_px, rng));
    }
  }
  return out;
}

// Four orbits from a side view (camera a few cm above the cup's rim, 0.3 m away) up to an oblique top view
// from another side, as in the cup demonstrations; the handle is seen from several directions.
std::vector<ViewSample> cup_views(const Scene& scene, const Pose& ee_T_cam, double noise_px, unsigned seed) {
  test::Random rng(seed);
  std::vector<ViewSample> out;
  const Eigen::Vector3d cup(scene.object.position_m.x(), scene.object.position_m.y(),
                            scene.table.height_m + 0.05);
  for (int demo = 0; demo < 4; ++demo) {
    const double from = -M_PI / 2 - 0.4 + 0.25 * demo, to = 0.3 * demo;
    for (int k = 0; k <= 20; ++k) {
      const double s = k / 20.0;
      const double azimuth = (1 - s) * from + s * to;
      const double distance = 0.32 - 0.12 * s, height = 0.08 + 0.16 * s;
      const Eigen::Vector3d eye =
          cup + Eigen::Vector3d(distance * std::cos(azimuth), distance * std::sin(azimuth), height);
      const Eigen::Vector3d aim = cup + Eigen::Vector3d(0.01 * std::sin(2 * s + demo), 0.0, -0.01);
      out.push_back(
          view(scene, ee_T_cam, test::look_at(eye, aim, M_PI / 2 + 0.2 * s), demo, 25 * k, noise_px, rng));
    }
  }
  return out;
}

double yaw_error(double a, double b, double period) {
  return std::abs(std::remainder(a - b, period));
}

TEST(SceneFit, NearestPointToRaysThroughAKnownPoint) {
  const Pose hand_eye = true_hand_eye();
  auto samples = mouse_views(scene_with(mouse_object(), 0.0), hand_eye, 0.0, 1);
  // Replace each box by a tiny box centred on the projection of one known point.
  const Eigen::Vector3d p(0.5, -0.3, 0.03);
  for (auto& s : samples) {
    const Pose base_T_cam = compose(s.base_T_ee, hand_eye);
    const auto px = project(kCamera, transform_point(inverse(base_T_cam), p));
    ASSERT_TRUE(px);
    s.box_px = {px->x() - 1, px->y() - 1, px->x() + 1, px->y() + 1};
  }
  EXPECT_LT((nearest_point_to_box_rays(samples, kCamera, hand_eye) - p).norm(), 1e-9);
}

// What a fit starts from for a task: the shape and the fixed numbers only (sizes and place are fitted).
SceneObject prior_of(const SceneObject& truth) {
  SceneObject p = truth;
  p.position_m = Eigen::Vector2d::Zero();
  p.yaw_rad = 0.0;
  if (p.shape == ObjectShape::cup) {
    p.size_m = Eigen::Vector3d(0.08, 0.08, 0.09);
    p.cup.bottom_diameter_m = 0.08;
    p.cup.handle = CupHandle{0.02, 0.075, 0.025, truth.cup.handle->thickness_m};
  }
  return p;
}

SceneFitOptions with_camera() {
  SceneFitOptions o;
  o.camera = kCamera;
  return o;
}

// One task's fit from the mouse approaches to `truth` at the true hand-eye, from its shape's prior.
SceneFitResult fit_one(const std::string& task, const Scene& truth, double noise_px, unsigned seed) {
  return fit_scene({{task, mouse_views(truth, true_hand_eye(), noise_px, seed), prior_of(truth.object)}},
                   with_camera());
}

TEST(SceneFit, RecoversABoxAndTheHandEyeFromExactBoxes) {
  const Scene truth = scene_with(mouse_object(), 0.0);
  const SceneFitResult fit = fit_one("mouse", truth, 0.0, 1);
  ASSERT_EQ(fit.tasks.size(), 1u);
  const SceneObject& got = fit.tasks[0].object;
  EXPECT_LT(fit.rms_px, 0.05);
  EXPECT_LT((got.position_m - truth.object.position_m).norm(), 1e-3);
  EXPECT_LT((got.size_m - truth.object.size_m).norm(), 1e-3);
  EXPECT_LT(yaw_error(got.yaw_rad, truth.object.yaw_rad, M_PI), 0.01);
  EXPECT_LT((fit.ee_T_cam.position - true_hand_eye().position).norm(), 2e-3);
  EXPECT_LT(fit.ee_T_cam.orientation.angularDistance(true_hand_eye().orientation), 0.005);
  // Every fitted number is reported, with a small standard error from exact boxes.
  ASSERT_EQ(fit.parameters.size(), 11u);  // hand-eye 6, box 5
  EXPECT_EQ(fit.parameters[3].name, "hand-eye x m");
  EXPECT_NEAR(fit.parameters[3].value, fit.ee_T_cam.position.x(), 1e-12);
  EXPECT_LT(fit.parameters[3].standard_error, 1e-3);
}

TEST(SceneFit, NoisyBoxesGiveResidualsAtTheNoiseLevel) {
  // Uniform ±2 px noise has an rms of 2/√3 = 1.15 px: the fit explains everything else.
  const Scene truth = scene_with(mouse_object(), 0.0);
  const SceneFitResult fit = fit_one("mouse", truth, 2.0, 3);
  EXPECT_LT(fit.rms_px, 1.25);
  EXPECT_GT(fit.rms_px, 0.9);
  EXPECT_LT((fit.tasks[0].object.position_m - truth.object.position_m).norm(), 0.01);
  EXPECT_LT(fit.ee_T_cam.orientation.angularDistance(true_hand_eye().orientation), 0.05);
}

TEST(SceneFit, Cylinder) {
  SceneObject cylinder = mouse_object();
  cylinder.shape = ObjectShape::cylinder;
  cylinder.size_m = Eigen::Vector3d(0.08, 0.08, 0.10);
  const SceneFitResult fit = fit_one("can", scene_with(cylinder, 0.0), 0.0, 1);
  EXPECT_LT(fit.rms_px, 0.05);
  EXPECT_LT((fit.tasks[0].object.position_m - cylinder.position_m).norm(), 1e-3);
  EXPECT_NEAR(fit.tasks[0].object.size_m.x(), 0.08, 1e-3);
  EXPECT_EQ(fit.tasks[0].object.size_m.z(), 0.10);  // a prior, kept
}

// Both tasks of one robot: the mouse from above and the cup from the side, one hand-eye, one table 1 cm below
// the base. Exact boxes: everything comes back, the handle's direction and reach included.
TEST(SceneFit, JointFitRecoversOneHandEyeTheTableAndBothObjects) {
  const Pose hand_eye = true_hand_eye();
  const double table = -0.01;
  const Scene mouse = scene_with(mouse_object(), table), cup = scene_with(cup_object(), table);
  SceneFitOptions o = with_camera();
  o.table = TableFit::shared;
  o.yaw_starts = 4;
  const SceneFitResult fit =
      fit_scene({{"mouse", mouse_views(mouse, hand_eye, 0.0, 1), prior_of(mouse.object)},
                 {"cup", cup_views(cup, hand_eye, 0.0, 2), prior_of(cup.object)}},
                o);
  ASSERT_EQ(fit.tasks.size(), 2u);
  EXPECT_LT(fit.tasks[0].rms_px, 0.1);
  EXPECT_LT(fit.tasks[1].rms_px, 0.1);
  EXPECT_LT((fit.ee_T_cam.position - hand_eye.position).norm(), 2e-3);
  EXPECT_LT(fit.ee_T_cam.orientation.angularDistance(hand_eye.orientation), 0.005);
  EXPECT_NEAR(fit.tasks[0].table_height_m, table, 2e-3);
  EXPECT_EQ(fit.tasks[0].table_height_m, fit.tasks[1].table_height_m);  // one table
  const SceneObject& m = fit.tasks[0].object;
  EXPECT_LT((m.position_m - mouse.object.position_m).norm(), 2e-3);
  EXPECT_LT((m.size_m.head<2>() - mouse.object.size_m.head<2>()).norm(), 2e-3);
  const SceneObject& c = fit.tasks[1].object;
  ASSERT_EQ(c.shape, ObjectShape::cup);
  ASSERT_TRUE(c.cup.handle);
  EXPECT_LT((c.position_m - cup.object.position_m).norm(), 2e-3);
  EXPECT_NEAR(c.size_m.x(), 0.09, 2e-3);
  EXPECT_NEAR(c.cup.bottom_diameter_m, 0.065, 3e-3);
  EXPECT_NEAR(c.size_m.z(), 0.095, 2e-3);
  EXPECT_LT(yaw_error(c.yaw_rad, 2.5, 2 * M_PI), 0.03);
  EXPECT_NEAR(c.cup.handle->reach_m, 0.025, 2e-3);
  EXPECT_EQ(c.cup.rim_width_m, 0.004);  // priors, kept
  EXPECT_EQ(c.cup.handle->thickness_m, 0.012);
}

// Tasks of different noise: weighted by 1/(their rms), the clean one decides the hand-eye.
TEST(SceneFit, TaskWeightsFollowEachTasksNoise) {
  const Pose hand_eye = true_hand_eye();
  SceneObject other = mouse_object();
  other.position_m = Eigen::Vector2d(0.45, -0.15);
  other.yaw_rad = 0.3;
  const Scene a = scene_with(mouse_object(), 0.0), b = scene_with(other, 0.0);
  SceneFitOptions o = with_camera();
  o.yaw_starts = 4;
  const SceneFitResult fit = fit_scene({{"clean", mouse_views(a, hand_eye, 0.3, 4), prior_of(a.object)},
                                        {"noisy", mouse_views(b, hand_eye, 6.0, 5), prior_of(b.object)}},
                                       o);
  EXPECT_NEAR(fit.tasks[0].weight, 1.0 / fit.tasks[0].rms_px, 0.2 / fit.tasks[0].rms_px);
  EXPECT_GT(fit.tasks[0].weight, 5.0 * fit.tasks[1].weight);
  EXPECT_LT(fit.tasks[0].rms_px, 0.3);
}

TEST(SceneFit, RejectsBadInput) {
  SceneFitOptions o = with_camera();
  EXPECT_THROW(fit_scene({}, o), std::invalid_argument);
  const Scene truth = scene_with(mouse_object(), 0.0);
  EXPECT_THROW(fit_scene({{"empty", {}, mouse_object()}}, o), std::invalid_argument);
  SceneObject bad_cup = cup_object();
  bad_cup.cup.rim_width_m = 0.05;  // wider than the cup's radius
  EXPECT_THROW(fit_scene({{"cup", mouse_views(truth, true_hand_eye(), 0.0, 1), bad_cup}}, o),
               std::invalid_argument);
  o.camera.fx = 0;
  EXPECT_THROW(fit_scene({{"mouse", mouse_views(truth, true_hand_eye(), 0.0, 1), mouse_object()}}, o),
               std::invalid_argument);
}

TEST(FitReport, ResidualsByDemoAndQuarter) {
  // A box seen from above; recorded boxes off by 1 px in u_min in the first quarter and by 3 px in the last.
  const Scene scene = scene_with(mouse_object(), 0.0);
  const Pose hand_eye = true_hand_eye();
  std::vector<ViewSample> views;
  test::Random rng(9);
  const Eigen::Vector3d above(0.52, -0.355, 0.4);
  for (int demo : {0, 1}) {
    for (int step = 0; step < 100; step += 10) {
      ViewSample v =
          view(scene, hand_eye, test::look_at(above, Eigen::Vector3d(0.52, -0.355, 0.0), 0.1 * step), demo,
               step, 0.0, rng);
      if (step < 25) v.box_px.u_min -= 1.0;
      if (step >= 75) v.box_px.u_min -= 3.0;
      views.push_back(v);
    }
  }
  const auto report = residuals_by_demo(scene, kCamera, hand_eye, views);
  ASSERT_EQ(report.size(), 2u);
  for (const auto& d : report) {
    EXPECT_EQ(d.all.views, 10);
    EXPECT_EQ(d.quarters[0].views, 3);  // steps 0, 10, 20 of 0..90
    EXPECT_NEAR(d.quarters[0].max_px, 1.0, 1e-6);
    EXPECT_NEAR(d.quarters[0].rms_px, 0.5, 1e-6);  // one coordinate of four off by 1
    EXPECT_NEAR(d.quarters[1].max_px, 0.0, 1e-6);
    EXPECT_NEAR(d.quarters[3].max_px, 3.0, 1e-6);
    EXPECT_NEAR(d.final_max_px, 3.0, 1e-6);
    EXPECT_NEAR(d.all.max_px, 3.0, 1e-6);
  }
  const std::string text = format_residuals(report);
  EXPECT_NE(text.find("demo 1: rms"), std::string::npos) << text;
  EXPECT_NE(text.find("by quarter rms 0.5/0.0/0.0/1.2"), std::string::npos) << text;
}

}  // namespace
}  // namespace ildvs::sim
