// The simulated camera's geometry and renderer: silhouette boxes against hand-computed projections, and the
// rendered object's pixels against the silhouette box (the renderer puts edges where the geometry says).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "core/frames.hpp"
#include "sim/render.hpp"
#include "sim/scene.hpp"
#include "sim_views.hpp"
#include "test_helpers.hpp"

namespace ildvs::sim {
namespace {

const CameraIntrinsics kCamera{600.0, 600.0, 320.0, 240.0, 640, 480};

// Looking straight down (camera z = −base z, camera x = base x, camera y = −base y) from `height` above the
// point (x, y) of the table.
Pose top_view(double x, double y, double height) {
  return {Eigen::Vector3d(x, y, height),
          Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))};
}

Scene box_scene(double yaw) {
  Scene s;
  s.object.shape = ObjectShape::box;
  s.object.size_m = Eigen::Vector3d(0.10, 0.05, 0.04);
  s.object.position_m = Eigen::Vector2d(0.5, -0.3);
  s.object.yaw_rad = yaw;
  s.table.centre_m = Eigen::Vector2d(0.5, -0.3);
  return s;
}

Scene cylinder_scene() {
  Scene s = box_scene(0.0);
  s.object.shape = ObjectShape::cylinder;
  s.object.size_m = Eigen::Vector3d(0.08, 0.08, 0.10);
  return s;
}

TEST(SimScene, BoxFromAboveIsItsTopFaceProjected) {
  // The top face (z = 0.04) is 0.46 m from a camera 0.5 m above the table and is the widest in the image.
  const auto box = silhouette_box(box_scene(0.0), kCamera, top_view(0.5, -0.3, 0.5));
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->u_min, 320.0 - 600.0 * 0.05 / 0.46, 1e-9);
  EXPECT_NEAR(box->u_max, 320.0 + 600.0 * 0.05 / 0.46, 1e-9);
  EXPECT_NEAR(box->v_min, 240.0 - 600.0 * 0.025 / 0.46, 1e-9);
  EXPECT_NEAR(box->v_max, 240.0 + 600.0 * 0.025 / 0.46, 1e-9);
}

TEST(SimScene, YawTurnsTheBoxInTheImage) {
  const auto box = silhouette_box(box_scene(M_PI / 2), kCamera, top_view(0.5, -0.3, 0.5));
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->width(), 2 * 600.0 * 0.025 / 0.46, 1e-9);
  EXPECT_NEAR(box->height(), 2 * 600.0 * 0.05 / 0.46, 1e-9);
}

TEST(SimScene, CylinderFromAboveIsItsTopRim) {
  const auto box = silhouette_box(cylinder_scene(), kCamera, top_view(0.5, -0.3, 0.5));
  ASSERT_TRUE(box);
  EXPECT_NEAR(box->width(), 2 * 600.0 * 0.04 / 0.40, 1e-6);
  EXPECT_NEAR(box->height(), 2 * 600.0 * 0.04 / 0.40, 1e-6);
}

TEST(SimScene, ObjectBehindTheCameraHasNoBox) {
  // Camera below the table looking down: the object is behind it.
  EXPECT_FALSE(silhouette_box(box_scene(0.0), kCamera, top_view(0.5, -0.3, -0.2)));
}

TEST(SimScene, ClipToImage) {
  const auto c = clip_to_image({-10.0, 20.0, 700.0, 500.0}, kCamera);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->u_min, 0.0);
  EXPECT_EQ(c->v_min, 20.0);
  EXPECT_EQ(c->u_max, 640.0);
  EXPECT_EQ(c->v_max, 480.0);
  EXPECT_FALSE(clip_to_image({650.0, 10.0, 700.0, 20.0}, kCamera));
}

TEST(SimScene, VisibleBoxOfAnObjectCutByTheImageBorder) {
  // A box turned by 45° seen from above, its centre on the left image border: the visible part is the right
  // half of a diamond. Its box spans the diamond's full height only at the border column, so it is exactly
  // the clipped box here; shifted so that only a corner is inside, the visible box is narrower in v.
  Scene s = box_scene(M_PI / 4);
  s.object.size_m = Eigen::Vector3d(0.1, 0.1, 0.0001);
  const double half_diag_px = 600.0 * 0.05 * std::sqrt(2.0) / 0.5;
  const Pose centred_on_border = top_view(0.5 + 320.0 / 600.0 * 0.5, -0.3, 0.5);
  const auto v = visible_box(s, kCamera, centred_on_border);
  ASSERT_TRUE(v);
  EXPECT_NEAR(v->u_min, 0.0, 1e-9);
  EXPECT_NEAR(v->u_max, half_diag_px, 0.05);
  EXPECT_NEAR(v->height(), 2 * half_diag_px, 0.05);
  // Only the right corner inside, half_diag/2 of it: the visible triangle's height is half_diag.
  const Pose corner_inside = top_view(0.5 + (320.0 + half_diag_px / 2) / 600.0 * 0.5, -0.3, 0.5);
  const auto c = visible_box(s, kCamera, corner_inside);
  const auto clipped = clip_to_image(*silhouette_box(s, kCamera, corner_inside), kCamera);
  ASSERT_TRUE(c && clipped);
  EXPECT_NEAR(c->width(), half_diag_px / 2, 0.05);
  EXPECT_NEAR(c->height(), half_diag_px, 0.05);
  EXPECT_NEAR(clipped->height(), 2 * half_diag_px, 0.05);
  // Entirely outside: nothing visible.
  EXPECT_FALSE(visible_box(s, kCamera, top_view(0.5 + 1.0, -0.3, 0.5)));
}

TEST(SimScene, RayHitsTheNearFaceWithItsNormal) {
  SceneObject box;
  box.size_m = Eigen::Vector3d(0.2, 0.1, 0.05);
  const auto top = intersect_object_local(box, Eigen::Vector3d(0.01, 0.02, 1.0), -Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->t, 0.95, 1e-12);
  EXPECT_EQ(top->normal, Eigen::Vector3d::UnitZ());
  const auto side = intersect_object_local(box, Eigen::Vector3d(-1.0, 0.0, 0.02), Eigen::Vector3d::UnitX());
  ASSERT_TRUE(side);
  EXPECT_NEAR(side->t, 0.9, 1e-12);
  EXPECT_EQ(side->normal, -Eigen::Vector3d::UnitX());
  EXPECT_FALSE(intersect_object_local(box, Eigen::Vector3d(0.5, 0.0, 1.0), -Eigen::Vector3d::UnitZ()));
  SceneObject cyl;
  cyl.shape = ObjectShape::cylinder;
  cyl.size_m = Eigen::Vector3d(0.1, 0.1, 0.2);
  const auto rim = intersect_object_local(cyl, Eigen::Vector3d(-1.0, 0.0, 0.1), Eigen::Vector3d::UnitX());
  ASSERT_TRUE(rim);
  EXPECT_NEAR(rim->t, 0.95, 1e-12);
  EXPECT_NEAR((rim->normal - Eigen::Vector3d(-1, 0, 0)).norm(), 0.0, 1e-12);
  const auto cap = intersect_object_local(cyl, Eigen::Vector3d(0.02, 0.0, 1.0), -Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(cap);
  EXPECT_NEAR(cap->t, 0.8, 1e-12);
  EXPECT_EQ(cap->normal, Eigen::Vector3d::UnitZ());
}

// Box of the mask's pixels in the edge convention (pixel i spans [i, i + 1)).
std::optional<Box> mask_box(const cv::Mat& mask) {
  std::vector<cv::Point> pts;
  cv::findNonZero(mask, pts);
  if (pts.empty()) return std::nullopt;
  const cv::Rect r = cv::boundingRect(pts);
  return Box{double(r.x), double(r.y), double(r.x + r.width), double(r.y + r.height)};
}

// Random views of each shape from 0.25–0.6 m, up to 50° off vertical and any roll: every rendered object edge
// lies within a pixel of the silhouette box, and the edges are not biased (a half-pixel shift in the
// sampling convention would show as a 0.5 px mean).
TEST(SimRender, ObjectPixelsMatchTheSilhouetteBox) {
  test::Random rng(7);
  for (const Scene& scene : {box_scene(0.4), cylinder_scene()}) {
    double signed_sum = 0.0, worst = 0.0;
    int n = 0;
    cv::Mat image, mask;
    for (int i = 0; i < 25; ++i) {
      const double tilt = rng.uniform(0.0, 50.0 * M_PI / 180);
      const double azimuth = rng.uniform(-M_PI, M_PI);
      const double dist = rng.uniform(0.25, 0.6);
      const Eigen::Vector3d target(0.5 + rng.uniform(-0.03, 0.03), -0.3 + rng.uniform(-0.03, 0.03), 0.02);
      const Eigen::Vector3d eye =
          target + dist * Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth),
                                          std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
      const Pose base_T_cam = test::look_at(eye, target, rng.uniform(-M_PI, M_PI));
      const auto expected = visible_box(scene, kCamera, base_T_cam);
      render(scene, kCamera, base_T_cam, image, &mask);
      ASSERT_EQ(image.type(), CV_8UC3);
      ASSERT_EQ(image.cols, 640);
      const auto got = mask_box(mask);
      ASSERT_TRUE(expected && got);
      const double e[4] = {got->u_min - expected->u_min, got->v_min - expected->v_min,
                           got->u_max - expected->u_max, got->v_max - expected->v_max};
      for (const double d : e) {
        signed_sum += d;
        worst = std::max(worst, std::abs(d));
        ++n;
      }
    }
    EXPECT_LE(worst, 1.0);
    EXPECT_LT(std::abs(signed_sum / n), 0.2);
  }
}

TEST(SimRender, TableHasTheCheckerAndTheObjectItsColour) {
  const Scene scene = box_scene(0.0);
  cv::Mat image;
  render(scene, kCamera, top_view(0.5, -0.3, 0.5), image);
  // Image centre: the top face, lit from above: colour × (ambient + (1 − ambient)·n·l).
  const double lit = scene.light.ambient + (1 - scene.light.ambient) * scene.light.towards_light.z();
  const cv::Vec3b centre = image.at<cv::Vec3b>(240, 320);
  EXPECT_NEAR(centre[2], scene.object.colour.r * lit, 1.0);
  EXPECT_NEAR(centre[0], scene.object.colour.b * lit, 1.0);
  // Two neighbouring checker squares on the table differ.
  const Pose view = top_view(0.5 + 0.025, -0.3 + 0.3, 0.5);
  render(scene, kCamera, view, image);
  const double px_per_m = 600.0 / 0.5;
  const cv::Vec3b a = image.at<cv::Vec3b>(240, 320);
  const cv::Vec3b b = image.at<cv::Vec3b>(240, 320 + static_cast<int>(0.05 * px_per_m));
  EXPECT_NE(a, b);
}

TEST(SimRender, NothingBeyondTheTableIsBackground) {
  Scene scene = box_scene(0.0);
  cv::Mat image;
  // Looking up at the sky.
  render(scene, kCamera, {Eigen::Vector3d(0.5, 0.0, 0.5), Eigen::Quaterniond::Identity()}, image);
  const cv::Vec3b bg(scene.background.b, scene.background.g, scene.background.r);
  EXPECT_EQ(image.at<cv::Vec3b>(0, 0), bg);
  EXPECT_EQ(image.at<cv::Vec3b>(479, 639), bg);
}

}  // namespace
}  // namespace ildvs::sim
