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

// A mug: 90 mm at the rim, 65 mm at the bottom, 95 mm high, a 4 mm wall, its handle towards yaw 0.7 rad.
SceneObject cup_object() {
  SceneObject o;
  o.shape = ObjectShape::cup;
  o.size_m = Eigen::Vector3d(0.09, 0.09, 0.095);
  o.cup.bottom_diameter_m = 0.065;
  o.cup.rim_width_m = 0.004;
  o.cup.floor_m = 0.008;
  o.cup.handle = CupHandle{0.02, 0.075, 0.025, 0.012};
  return o;
}

Scene cup_scene() {
  Scene s = box_scene(0.0);
  s.object = cup_object();
  s.object.position_m = Eigen::Vector2d(0.5, -0.3);
  s.object.yaw_rad = 0.7;
  s.table.height_m = -0.01;
  return s;
}

// Random views of the scene's object from 0.2–0.5 m, up to 70° off vertical and any roll; `spread` moves the
// aim so that some views cut the object by the image border.
std::vector<Pose> random_views(const Scene& scene, int count, double spread, unsigned seed) {
  test::Random rng(seed);
  std::vector<Pose> out;
  const Eigen::Vector3d centre(scene.object.position_m.x(), scene.object.position_m.y(),
                               scene.table.height_m + scene.object.size_m.z() / 2);
  for (int i = 0; i < count; ++i) {
    const double tilt = rng.uniform(0.0, 70.0 * M_PI / 180);
    const double azimuth = rng.uniform(-M_PI, M_PI);
    const double dist = rng.uniform(0.2, 0.5);
    const Eigen::Vector3d target =
        centre + Eigen::Vector3d(rng.uniform(-spread, spread), rng.uniform(-spread, spread), 0.0);
    const Eigen::Vector3d eye =
        centre + dist * Eigen::Vector3d(std::sin(tilt) * std::cos(azimuth),
                                        std::sin(tilt) * std::sin(azimuth), std::cos(tilt));
    out.push_back(test::look_at(eye, target, rng.uniform(-M_PI, M_PI)));
  }
  return out;
}

// The cup's surface sampled densely, straight from its description (not from sim's parts), in the base frame:
// the outer cone, the rim's annulus, the bottom, and the handle slab as a solid grid.
std::vector<Eigen::Vector3d> cup_surface_samples(const Scene& scene) {
  const SceneObject& o = scene.object;
  const double rb = o.cup.bottom_diameter_m / 2, rt = o.size_m.x() / 2, h = o.size_m.z();
  const auto radius = [&](double z) { return rb + (rt - rb) * z / h; };
  std::vector<Eigen::Vector3d> local;
  for (int i = 0; i < 720; ++i) {
    const double a = 2 * M_PI * i / 720;
    for (int k = 0; k <= 400; ++k) {
      const double z = h * k / 400;
      local.emplace_back(radius(z) * std::cos(a), radius(z) * std::sin(a), z);
    }
    for (int k = 0; k <= 10; ++k) {
      const double r = rb * k / 10;
      local.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    }
  }
  const CupHandle& k = *o.cup.handle;
  const double x_out = std::max(radius(k.bottom_m), radius(k.top_m)) + k.reach_m;
  for (int iz = 0; iz <= 100; ++iz) {
    const double z = k.bottom_m + (k.top_m - k.bottom_m) * iz / 100;
    const double x_in = radius(z) - o.cup.rim_width_m / 2;
    for (int ix = 0; ix <= 100; ++ix) {
      for (int iy = 0; iy <= 4; ++iy)
        local.emplace_back(x_in + (x_out - x_in) * ix / 100, k.thickness_m * (iy / 4.0 - 0.5), z);
    }
  }
  std::vector<Eigen::Vector3d> base;
  const Pose base_T_obj = base_T_object(scene);
  for (const auto& p : local)
    base.push_back(transform_point(base_T_obj, p));
  return base;
}

// The box of the samples' projections, and of those inside the image only.
struct SampledBoxes {
  std::optional<Box> all;
  std::optional<Box> inside;
};

SampledBoxes sampled_boxes(const std::vector<Eigen::Vector3d>& points, const Pose& base_T_cam) {
  SampledBoxes out;
  const Pose cam_T_base = inverse(base_T_cam);
  const auto grow = [](std::optional<Box>& b, const Eigen::Vector2d& p) {
    if (!b) b = Box{p.x(), p.y(), p.x(), p.y()};
    b = Box{std::min(b->u_min, p.x()), std::min(b->v_min, p.y()), std::max(b->u_max, p.x()),
            std::max(b->v_max, p.y())};
  };
  for (const auto& p : points) {
    const auto px = project(kCamera, transform_point(cam_T_base, p));
    if (!px) continue;
    grow(out.all, *px);
    if (px->x() >= 0 && px->x() <= kCamera.width && px->y() >= 0 && px->y() <= kCamera.height)
      grow(out.inside, *px);
  }
  return out;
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

TEST(SimScene, CupSilhouetteBoxMatchesItsSampledSurface) {
  // Whole views: the box of 300 000 surface samples; views cut by the border: the box of the samples inside
  // the image (the sampled points fill the silhouette, so that box is the visible box, to the sampling's
  // ~0.5 px spacing).
  const Scene scene = cup_scene();
  const auto samples = cup_surface_samples(scene);
  int whole = 0, cut = 0;
  for (const Pose& view : random_views(scene, 40, 0.12, 11)) {
    const SampledBoxes brute = sampled_boxes(samples, view);
    const auto silhouette = silhouette_box(scene, kCamera, view);
    ASSERT_TRUE(silhouette && brute.all);
    EXPECT_NEAR(silhouette->u_min, brute.all->u_min, 0.1);
    EXPECT_NEAR(silhouette->v_min, brute.all->v_min, 0.1);
    EXPECT_NEAR(silhouette->u_max, brute.all->u_max, 0.1);
    EXPECT_NEAR(silhouette->v_max, brute.all->v_max, 0.1);
    const auto visible = visible_box(scene, kCamera, view);
    ASSERT_EQ(visible.has_value(), brute.inside.has_value());
    if (!visible) continue;
    EXPECT_NEAR(visible->u_min, brute.inside->u_min, 1.0);
    EXPECT_NEAR(visible->v_min, brute.inside->v_min, 1.0);
    EXPECT_NEAR(visible->u_max, brute.inside->u_max, 1.0);
    EXPECT_NEAR(visible->v_max, brute.inside->v_max, 1.0);
    const bool is_cut = clip_to_image(*silhouette, kCamera)->width() < silhouette->width() ||
                        clip_to_image(*silhouette, kCamera)->height() < silhouette->height();
    (is_cut ? cut : whole) += 1;
  }
  EXPECT_GE(whole, 10);  // both kinds of view were checked
  EXPECT_GE(cut, 5);
}

TEST(SimScene, TheHandleWidensTheBoxOnItsSide) {
  // From above, image x along base x: a handle towards +x adds its reach beyond the rim on the right only.
  Scene with = cup_scene();
  with.object.yaw_rad = 0.0;
  Scene without = with;
  without.object.cup.handle.reset();
  const Pose above = top_view(0.5, -0.3, 0.4);
  const auto a = silhouette_box(with, kCamera, above), b = silhouette_box(without, kCamera, above);
  ASSERT_TRUE(a && b);
  const double depth_top = 0.4 - (-0.01 + 0.075);  // the handle's top face
  const double x_out = 0.0325 + (0.045 - 0.0325) * 0.075 / 0.095 + 0.025;
  EXPECT_NEAR(a->u_max, 320.0 + 600.0 * x_out / depth_top, 1e-6);
  EXPECT_NEAR(a->u_min, b->u_min, 1e-9);
  EXPECT_NEAR(b->width(), 2 * 600.0 * 0.045 / (0.4 - (-0.01 + 0.095)), 1e-3);
}

TEST(SimScene, CupOpening) {
  const Scene scene = cup_scene();
  const auto opening = cup_opening(scene);
  ASSERT_TRUE(opening);
  EXPECT_NEAR((opening->centre_m - Eigen::Vector3d(0.5, -0.3, -0.01 + 0.095)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(opening->radius_m, 0.045 - 0.004, 1e-12);
  EXPECT_EQ(opening->rim_width_m, 0.004);
  EXPECT_FALSE(cup_opening(box_scene(0.0)));
}

TEST(SimScene, CupShapeProblemsNameTheKey) {
  EXPECT_FALSE(cup_shape_problem(cup_object()));
  const auto problem = [](auto change) {
    SceneObject o = cup_object();
    change(o);
    const auto p = cup_shape_problem(o);
    return p ? p->key : std::string("none");
  };
  EXPECT_EQ(problem([](SceneObject& o) { o.size_m.y() = 0.08; }), "size_m");
  EXPECT_EQ(problem([](SceneObject& o) { o.cup.rim_width_m = 0.033; }), "rim_width_m");  // > bottom radius
  EXPECT_EQ(problem([](SceneObject& o) { o.cup.floor_m = 0.095; }), "floor_m");
  EXPECT_EQ(problem([](SceneObject& o) { o.cup.handle->top_m = 0.1; }), "handle");
  EXPECT_EQ(problem([](SceneObject& o) { o.cup.handle->reach_m = 0.0; }), "handle.reach_m");
  // √(4·r·w − w²) at the handle's narrower end (r = 35.1 mm at 20 mm): 23.4 mm.
  EXPECT_EQ(problem([](SceneObject& o) { o.cup.handle->thickness_m = 0.023; }), "none");
  EXPECT_EQ(problem([](SceneObject& o) { o.cup.handle->thickness_m = 0.024; }), "handle.thickness_m");
}

TEST(SimScene, RaysMeetTheCupOutsideInsideTheOpeningAndTheHandle) {
  const SceneObject cup = cup_object();  // its own frame: handle towards +x
  const double rb = 0.0325, rt = 0.045, h = 0.095, w = 0.004, k = (rt - rb) / h;
  const auto radius = [&](double z) { return rb + k * z; };
  // Beside the cup: nothing.
  EXPECT_FALSE(intersect_object_local(cup, Eigen::Vector3d(1.0, 0.1, 0.05), -Eigen::Vector3d::UnitX()));
  // The outer wall from −x at 50 mm: the cone's normal leans down by atan(k).
  const auto wall = intersect_object_local(cup, Eigen::Vector3d(-1.0, 0.0, 0.05), Eigen::Vector3d::UnitX());
  ASSERT_TRUE(wall);
  EXPECT_NEAR(wall->t, 1.0 - radius(0.05), 1e-12);
  EXPECT_NEAR((wall->normal - Eigen::Vector3d(-1.0, 0.0, -k).normalized()).norm(), 0.0, 1e-9);
  // The rim from above.
  const auto rim =
      intersect_object_local(cup, Eigen::Vector3d(-(rt - w / 2), 0.0, 1.0), -Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(rim);
  EXPECT_NEAR(rim->t, 1.0 - h, 1e-12);
  EXPECT_EQ(rim->normal, Eigen::Vector3d::UnitZ());
  // Straight down the axis: through the opening onto the inner floor.
  const auto floor = intersect_object_local(cup, Eigen::Vector3d(0.0, 0.0, 1.0), -Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(floor);
  EXPECT_NEAR(floor->t, 1.0 - 0.008, 1e-12);
  EXPECT_EQ(floor->normal, Eigen::Vector3d::UnitZ());
  // Slanting in through the opening onto the inner wall (towards the handle's side, which stays outside):
  // x = t, z = h + 0.01 − t meets x = rb − w + k·z at t = (rb − w + k(h + 0.01))/(1 + k); its normal faces
  // the axis and up.
  const auto inner =
      intersect_object_local(cup, Eigen::Vector3d(0.0, 0.0, h + 0.01), Eigen::Vector3d(1.0, 0.0, -1.0));
  ASSERT_TRUE(inner);
  EXPECT_NEAR(inner->t, (rb - w + k * (h + 0.01)) / (1 + k), 1e-12);
  EXPECT_NEAR((inner->normal - Eigen::Vector3d(-1.0, 0.0, k).normalized()).norm(), 0.0, 1e-9);
  // The handle: its outer face from +x, its top from above.
  const double x_out = radius(0.075) + 0.025;
  const auto outer = intersect_object_local(cup, Eigen::Vector3d(1.0, 0.0, 0.05), -Eigen::Vector3d::UnitX());
  ASSERT_TRUE(outer);
  EXPECT_NEAR(outer->t, 1.0 - x_out, 1e-12);
  EXPECT_EQ(outer->normal, Eigen::Vector3d::UnitX());
  const auto top =
      intersect_object_local(cup, Eigen::Vector3d(x_out - 0.005, 0.0, 1.0), -Eigen::Vector3d::UnitZ());
  ASSERT_TRUE(top);
  EXPECT_NEAR(top->t, 1.0 - 0.075, 1e-12);
  EXPECT_EQ(top->normal, Eigen::Vector3d::UnitZ());
  // Past the handle's side (|y| > thickness/2): the body behind it.
  const auto past = intersect_object_local(cup, Eigen::Vector3d(1.0, 0.007, 0.05), -Eigen::Vector3d::UnitX());
  ASSERT_TRUE(past);
  EXPECT_NEAR(past->t, 1.0 - std::sqrt(radius(0.05) * radius(0.05) - 0.007 * 0.007), 1e-12);
  // A ray starting inside the cup hits nothing.
  EXPECT_FALSE(intersect_object_local(cup, Eigen::Vector3d(0.0, 0.0, 0.05), Eigen::Vector3d::UnitX()));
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
  for (const Scene& scene : {box_scene(0.4), cylinder_scene(), cup_scene()}) {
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

// The colour detector (perception's default: hue 170..10, saturation ≥ 120, value ≥ 60) sees the whole cup,
// inside and handle included, as one blob, cut by the border or not; its mask box is the visible box.
TEST(SimRender, TheCupIsOneRedBlobWhoseBoxIsTheVisibleBox) {
  const Scene scene = cup_scene();
  cv::Mat image, mask, hsv, labels;
  int cut = 0;
  for (const Pose& view : random_views(scene, 12, 0.1, 5)) {
    render(scene, kCamera, view, image, &mask);
    cv::cvtColor(image, hsv, cv::COLOR_BGR2HSV);
    int object_pixels = 0, red_pixels = 0;
    for (int v = 0; v < mask.rows; ++v) {
      for (int u = 0; u < mask.cols; ++u) {
        if (!mask.at<std::uint8_t>(v, u)) continue;
        ++object_pixels;
        const cv::Vec3b p = hsv.at<cv::Vec3b>(v, u);
        if ((p[0] >= 170 || p[0] <= 10) && p[1] >= 120 && p[2] >= 60) ++red_pixels;
      }
    }
    ASSERT_GT(object_pixels, 1000);
    EXPECT_EQ(red_pixels, object_pixels);
    EXPECT_EQ(cv::connectedComponents(mask, labels, 8), 2);  // the background and one blob
    const auto expected = visible_box(scene, kCamera, view);
    const auto got = mask_box(mask);
    ASSERT_TRUE(expected && got);
    EXPECT_NEAR(got->u_min, expected->u_min, 1.0);
    EXPECT_NEAR(got->v_min, expected->v_min, 1.0);
    EXPECT_NEAR(got->u_max, expected->u_max, 1.0);
    EXPECT_NEAR(got->v_max, expected->v_max, 1.0);
    if (expected->u_min < 0.5 || expected->v_min < 0.5 || expected->u_max > 639.5 || expected->v_max > 479.5)
      ++cut;
  }
  EXPECT_GE(cut, 2);
}

TEST(SimRender, FromAboveTheCupsInsideIsSeen) {
  // Straight down the axis the floor is lit like the rim (both face up); just inside the rim the inner wall
  // faces the axis: on the light's side it is darker than the rim, opposite it brighter.
  const Scene scene = cup_scene();
  cv::Mat image;
  render(scene, kCamera, top_view(0.5, -0.3, 0.4), image);
  const auto red = [&](double x, double y) {
    const Pose base_T_cam = top_view(0.5, -0.3, 0.4);
    const auto px = project(kCamera, transform_point(inverse(base_T_cam), Eigen::Vector3d(x, y, 0.085)));
    return image.at<cv::Vec3b>(static_cast<int>(px->y()), static_cast<int>(px->x()))[2];
  };
  const Eigen::Vector2d to_light = scene.light.towards_light.head<2>().normalized();
  const Eigen::Vector2d c(0.5, -0.3);
  const double rim = 0.045 - 0.002, inside = 0.041 - 0.0015;  // radii: the rim's middle, just inside it
  const Eigen::Vector2d rim_p = c + rim * to_light, wall_lit_side = c + inside * to_light,
                        wall_far_side = c - inside * to_light;
  EXPECT_EQ(red(c.x(), c.y()), red(rim_p.x(), rim_p.y()));
  EXPECT_LT(red(wall_lit_side.x(), wall_lit_side.y()), red(rim_p.x(), rim_p.y()) - 10);
  EXPECT_GT(red(wall_far_side.x(), wall_far_side.y()), red(wall_lit_side.x(), wall_lit_side.y()) + 10);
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
