// The point-feature interaction matrix against finite differences of real projections (docs/design.md §3.2).
#include "core/interaction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/box_features.hpp"
#include "core/frames.hpp"
#include "test_helpers.hpp"

namespace ildvs {
namespace {

// Pixel of a camera-frame point after the camera moved for time t at constant body twist v:
// the point in the moved camera frame is R(tω)ᵀ(P − t v) to first order, which is all a derivative at t = 0
// needs.
Eigen::Vector2d pixel_after(const CameraIntrinsics& c, const Eigen::Vector3d& p, const Twist& v, double t) {
  const Eigen::Vector3d moved = from_rotation_vector(t * v.tail<3>()).conjugate() * (p - t * v.head<3>());
  return *project(c, moved);
}

TEST(InteractionMatrix, MatchesFiniteDifferencesOfProjectedPoints) {
  test::Random rng(20);
  const CameraIntrinsics cam = test::test_camera();
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d p(rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2), rng.uniform(0.1, 2.0));
    const Twist v = rng.matrix<6, 1>();
    const Eigen::Vector2d px = *project(cam, p);
    const double h = 1e-5;
    const Eigen::Vector2d fd = (pixel_after(cam, p, v, h) - pixel_after(cam, p, v, -h)) / (2 * h);
    const Eigen::Vector2d model = point_interaction_pixels(cam, px, p.z()) * v;
    EXPECT_LE((model - fd).norm(), 1e-6 * fd.norm()) << "trial " << trial;
  }
}

TEST(InteractionMatrix, StacksTheFourCornersAtThePolicyDepth) {
  const CameraIntrinsics cam = test::test_camera();
  const CornerFeatures s = corner_features(Box{200, 150, 350, 300});
  const InteractionResult r = corner_interaction(s, cam, DepthPolicy::constant(0.5));
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_EQ(r.depth_m, 0.5);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Matrix<double, 2, 6> corner = point_interaction_pixels(cam, s.segment<2>(2 * i), 0.5);
    EXPECT_TRUE((r.L.block<2, 6>(2 * i, 0) - corner).isZero());
  }
  // Row 0 of corner C1 = (200, 150): x = (200 − 320)/600 = −0.2, so ∂u/∂v_x = −f_x/Z = −1200.
  EXPECT_NEAR(r.L(0, 0), -1200.0, 1e-9);
  EXPECT_NEAR(r.L(0, 2), 600.0 * -0.2 / 0.5, 1e-9);
}

TEST(DepthPolicy, ObjectSizeGivesFocalLengthTimesSizeOverSide) {
  const CameraIntrinsics cam = test::test_camera();
  // A 150 px box of a 0.1 m object at f_x = 600: Z = 600 · 0.1 / 150 = 0.4 m.
  const DepthEstimate d =
      estimate_depth(corner_features(Box{100, 100, 250, 250}), cam, DepthPolicy::from_object_size(0.1));
  EXPECT_EQ(d.status, Status::ok);
  EXPECT_NEAR(d.depth_m, 0.4, 1e-12);
}

TEST(DepthPolicy, RejectsTinyZeroAndNonFiniteDepths) {
  const CameraIntrinsics cam = test::test_camera();
  const CornerFeatures s = corner_features(Box{100, 100, 250, 250});
  EXPECT_EQ(corner_interaction(s, cam, DepthPolicy::constant(0.0)).status, Status::bad_depth);
  EXPECT_EQ(corner_interaction(s, cam, DepthPolicy::constant(-0.3)).status, Status::bad_depth);
  EXPECT_EQ(corner_interaction(s, cam, DepthPolicy::constant(0.005)).status, Status::bad_depth);
  EXPECT_EQ(corner_interaction(s, cam, DepthPolicy::constant(std::nan(""))).status, Status::bad_depth);
  const CornerFeatures degenerate = corner_features(Box{100, 100, 100, 100});
  EXPECT_EQ(corner_interaction(degenerate, cam, DepthPolicy::from_object_size(0.1)).status,
            Status::bad_depth);
  // An object 0.1 m wide spanning 10⁵ px would be 0.6 mm away: refused, not a huge 1/Z.
  const CornerFeatures huge = corner_features(Box{-5e4, -5e4, 5e4, 5e4});
  EXPECT_EQ(corner_interaction(huge, cam, DepthPolicy::from_object_size(0.1)).status, Status::bad_depth);
  const InteractionResult r = corner_interaction(s, cam, DepthPolicy::constant(0.0));
  EXPECT_TRUE(r.L.isZero());
}

TEST(InteractionMatrix, RejectsBadIntrinsicsAndNonFiniteFeatures) {
  CornerFeatures s = corner_features(Box{100, 100, 250, 250});
  CameraIntrinsics cam = test::test_camera();
  cam.fx = 0.0;
  EXPECT_EQ(corner_interaction(s, cam, DepthPolicy::constant(0.5)).status, Status::invalid_parameters);
  s(2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(corner_interaction(s, test::test_camera(), DepthPolicy::constant(0.5)).status,
            Status::non_finite_input);
}

}  // namespace
}  // namespace ildvs

namespace ildvs {
namespace {

const CameraIntrinsics kCam{609.18, 611.49, 315.01, 246.18, 640, 480};

// The squared box a camera at `cam` sees of a 6 × 4 cm rectangle 30 cm ahead, clipped to the image as a
// detector's would be.
Box seen_raw(const Pose& cam, const Eigen::Vector3d& centre) {
  Box b{1e9, 1e9, -1e9, -1e9};
  for (const double dx : {-0.03, 0.03}) {
    for (const double dy : {-0.02, 0.02}) {
      const auto px =
          project(kCam, inverse(cam).orientation * (centre + Eigen::Vector3d(dx, dy, 0) - cam.position));
      b = {std::min(b.u_min, px->x()), std::min(b.v_min, px->y()), std::max(b.u_max, px->x()),
           std::max(b.v_max, px->y())};
    }
  }
  return {std::clamp(b.u_min, 0.0, 640.0), std::clamp(b.v_min, 0.0, 480.0), std::clamp(b.u_max, 0.0, 640.0),
          std::clamp(b.v_max, 0.0, 480.0)};
}

// Predicted against finite-difference rates of the squared corners, for each camera translation direction
// (the translations are what the paper split's primary task moves; under a rotation the extreme points of a
// rectangle's edges are its corners, which either model only averages).
double model_error(const Eigen::Vector3d& centre, InteractionModel model) {
  const Box raw = seen_raw(Pose::identity(), centre);
  const DepthPolicy depth = DepthPolicy::constant(centre.z());
  const InteractionMatrix L = model == InteractionModel::squared_box
                                  ? squared_box_interaction(raw, kCam, depth).L
                                  : corner_interaction(corner_features(square(raw)), kCam, depth).L;
  double worst = 0.0;
  const double h = 1e-5;
  for (int k = 0; k < 3; ++k) {
    Twist v = Twist::Zero();
    v[k] = 1.0;
    Pose moved;
    moved.position = h * v.head<3>();
    moved.orientation = from_rotation_vector(h * v.tail<3>());
    const CornerFeatures rate =
        (corner_features(square(seen_raw(moved, centre))) - corner_features(square(raw))) / h;
    worst = std::max(worst, (L * v - rate).norm() / std::max(1.0, rate.norm()));
  }
  return worst;
}

TEST(SquaredBoxInteraction, InsideTheImageBothModelsAgreeWithTheBox) {
  // A 6 × 4 cm patch seen whole: a translation scales and shifts its image, which both models capture.
  const Eigen::Vector3d centre(0.01, 0.02, 0.3);
  EXPECT_LT(model_error(centre, InteractionModel::squared_box), 0.01);
  EXPECT_LT(model_error(centre, InteractionModel::corner_points), 0.01);
}

TEST(SquaredBoxInteraction, AnEdgeTheBorderClipsStaysPut) {
  // The patch reaching beyond the right and bottom borders, as the cup task ends: two edges pinned.
  const Eigen::Vector3d centre(0.16, 0.11, 0.3);
  const Box raw = seen_raw(Pose::identity(), centre);
  ASSERT_EQ(raw.u_max, 640.0);
  ASSERT_EQ(raw.v_max, 480.0);
  EXPECT_LT(model_error(centre, InteractionModel::squared_box), 0.05);
  EXPECT_GT(model_error(centre, InteractionModel::corner_points), 0.5);
  // Only two edges carry information: translation has a direction the box cannot see.
  const InteractionMatrix L = squared_box_interaction(raw, kCam, DepthPolicy::constant(0.3)).L;
  const Eigen::JacobiSVD<Eigen::Matrix<double, 8, 3>> svd(L.leftCols<3>());
  EXPECT_LT(svd.singularValues()(2), 1e-9 * svd.singularValues()(0));
  EXPECT_GT(svd.singularValues()(1), 1e-3 * svd.singularValues()(0));
}

TEST(SquaredBoxInteraction, RefusesBadInput) {
  EXPECT_EQ(squared_box_interaction({10, 10, 10, 50}, kCam, DepthPolicy::constant(0.3)).status,
            Status::bad_depth);
  EXPECT_EQ(squared_box_interaction({10, NAN, 40, 50}, kCam, DepthPolicy::constant(0.3)).status,
            Status::non_finite_input);
  EXPECT_EQ(squared_box_interaction({10, 10, 40, 50}, CameraIntrinsics{}, DepthPolicy::constant(0.3)).status,
            Status::invalid_parameters);
}

// The table-plane depth is the camera-frame z of a real point on the plane seen at that pixel: random camera
// poses above the plane, random points on it, projected, and the depth recovered from the pixel alone.
TEST(TablePlaneDepth, RecoversTheDepthOfProjectedPointsOnThePlane) {
  test::Random rng(31);
  const CameraIntrinsics cam = test::test_camera();
  const double plane_z = 0.03;
  int checked = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    Pose base_T_cam;
    base_T_cam.position =
        Eigen::Vector3d(rng.uniform(0.3, 0.6), rng.uniform(-0.3, 0.3), rng.uniform(0.15, 0.6));
    // Looking roughly down (the camera's z towards −z of the base) at any heading, tilted up to about 40°.
    base_T_cam.orientation =
        from_rotation_vector(Eigen::Vector3d(0.0, 0.0, rng.uniform(-3.0, 3.0))) *
        from_rotation_vector(Eigen::Vector3d(M_PI, 0.0, 0.0)) *
        from_rotation_vector(Eigen::Vector3d(rng.uniform(-0.7, 0.7), rng.uniform(-0.7, 0.7), 0.0));
    const Eigen::Vector3d on_plane(rng.uniform(0.2, 0.7), rng.uniform(-0.4, 0.4), plane_z);
    const Eigen::Vector3d in_cam = base_T_cam.orientation.conjugate() * (on_plane - base_T_cam.position);
    const auto px = project(cam, in_cam, 0.02);
    if (!px || px->x() < 0 || px->y() < 0 || px->x() > cam.width || px->y() > cam.height)
      continue;  // not seen
    const DepthEstimate z = depth_on_plane(base_T_cam, cam, *px, plane_z, 0.01);
    ASSERT_EQ(z.status, Status::ok) << "trial " << trial;
    EXPECT_NEAR(z.depth_m, in_cam.z(), 1e-9) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 150);  // about a fifth of the points are in view
}

TEST(TablePlaneDepth, RefusesRaysThatMissThePlaneAndNonFiniteInput) {
  const CameraIntrinsics cam = test::test_camera();
  const Eigen::Vector2d centre(cam.cx, cam.cy);
  Pose up;  // identity: the optical axis is +z of the base, away from a plane below
  up.position = Eigen::Vector3d(0.0, 0.0, 0.5);
  EXPECT_EQ(depth_on_plane(up, cam, centre, 0.0, 0.01).status, Status::bad_depth);
  Pose level = up;  // the optical axis along +x: parallel to the plane
  level.orientation = from_rotation_vector(Eigen::Vector3d(0.0, M_PI / 2, 0.0));
  EXPECT_EQ(depth_on_plane(level, cam, centre, 0.0, 0.01).status, Status::bad_depth);
  Pose down = up;
  down.orientation = from_rotation_vector(Eigen::Vector3d(M_PI, 0.0, 0.0));
  EXPECT_NEAR(depth_on_plane(down, cam, centre, 0.0, 0.01).depth_m, 0.5, 1e-12);
  EXPECT_EQ(depth_on_plane(down, cam, centre, 0.495, 0.01).status, Status::bad_depth);  // nearer than 1 cm
  EXPECT_EQ(depth_on_plane(down, cam, Eigen::Vector2d(NAN, 0.0), 0.0, 0.01).status, Status::non_finite_input);
  down.position.x() = NAN;
  EXPECT_EQ(depth_on_plane(down, cam, centre, 0.0, 0.01).status, Status::non_finite_input);
}

TEST(TablePlaneDepth, ResolvesIntoAConstantAtTheBoxCentreAndLeavesOtherPoliciesAlone) {
  const CameraIntrinsics cam = test::test_camera();
  Pose down;
  down.position = Eigen::Vector3d(0.0, 0.0, 0.4);
  down.orientation = from_rotation_vector(Eigen::Vector3d(M_PI, 0.0, 0.0));
  const CornerFeatures s = corner_features(Box{cam.cx - 50, cam.cy - 40, cam.cx + 50, cam.cy + 40});
  const ResolvedDepth r = resolve_depth(DepthPolicy::on_table_plane(0.1), s, cam, down);
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_EQ(r.policy.kind, DepthPolicy::Kind::constant);
  EXPECT_NEAR(r.policy.value, 0.3, 1e-12);
  // Unresolved, the law refuses it rather than guess.
  EXPECT_EQ(estimate_depth(s, cam, DepthPolicy::on_table_plane(0.1)).status, Status::bad_depth);
  const ResolvedDepth same = resolve_depth(DepthPolicy::from_object_size(0.1), s, cam, down);
  EXPECT_EQ(same.policy.kind, DepthPolicy::Kind::object_size);
  EXPECT_EQ(same.policy.value, 0.1);
}

}  // namespace
}  // namespace ildvs
