// Corners carried through a camera displacement (core/feature_transport.hpp), against what the camera really
// sees after the motion.
#include "core/feature_transport.hpp"

#include <gtest/gtest.h>

#include "core/box_features.hpp"
#include "core/frames.hpp"
#include "core/so3.hpp"
#include "test_helpers.hpp"

namespace ildvs {
namespace {

const CameraIntrinsics kCamera{609.18, 611.49, 315.01, 246.18, 640, 480};

// The squared box of a square patch of side `side` at depth z in front of a camera pose (camera frame =
// base).
CornerFeatures seen_box(const Pose& base_T_cam, const Eigen::Vector3d& centre, double side) {
  Box b{1e9, 1e9, -1e9, -1e9};
  for (const double dx : {-side / 2, side / 2}) {
    for (const double dy : {-side / 2, side / 2}) {
      const auto px =
          project(kCamera, transform_point(inverse(base_T_cam), centre + Eigen::Vector3d(dx, dy, 0.0)));
      b = {std::min(b.u_min, px->x()), std::min(b.v_min, px->y()), std::max(b.u_max, px->x()),
           std::max(b.v_max, px->y())};
    }
  }
  return corner_features(square(b));
}

TEST(FeatureTransport, NoMotionKeepsTheBox) {
  const CornerFeatures s = corner_features({200, 150, 320, 270});
  const TransportResult r = transport_corners(s, Pose::identity(), kCamera, DepthPolicy::constant(0.3));
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_LT((r.corners - s).norm(), 1e-9);
}

TEST(FeatureTransport, MatchesTheBoxSeenAfterTheMotion) {
  // A 6 cm patch 35 cm ahead; the camera moves a few cm and turns a few degrees, as in 0.1–1 s of servoing.
  const Eigen::Vector3d centre(0.02, -0.01, 0.35);
  const double side = 0.06;
  const DepthPolicy depth = DepthPolicy::from_object_size(side);
  test::Random rng(31);
  double error_sum = 0.0, moved_sum = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const Pose then = Pose::identity();
    const Pose now{rng.matrix<3, 1>(-0.03, 0.03), from_rotation_vector(rng.matrix<3, 1>(-0.08, 0.08))};
    const CornerFeatures before = seen_box(then, centre, side);
    const CornerFeatures after = seen_box(now, centre, side);
    const TransportResult r = transport_corners(before, compose(inverse(now), then), kCamera, depth);
    ASSERT_EQ(r.status, Status::ok);
    // The motion moves the box by tens of pixels; the transport removes most of that. What remains is the box
    // model: a roll about the optical axis turns the patch, whose bounding box grows, while the four box
    // corners taken as points only turn (up to ~8 px here for a 0.08 rad roll of a 60 px square).
    const double moved = (after - before).norm(), error = (r.corners - after).norm();
    EXPECT_LT(error, 0.35 * moved + 10.0) << "trial " << trial << ", moved " << moved;
    error_sum += error;
    moved_sum += moved;
  }
  EXPECT_LT(error_sum / moved_sum, 0.15);  // on average, over 85 % of the box's motion is predicted
}

TEST(FeatureTransport, APureRotationIsExactAtAnyDepth) {
  const CornerFeatures s = corner_features(square({300, 220, 330, 250}));
  const Pose turn{Eigen::Vector3d::Zero(), from_rotation_vector(Eigen::Vector3d(0.0, 0.05, 0.0))};
  const TransportResult near = transport_corners(s, turn, kCamera, DepthPolicy::constant(0.1));
  const TransportResult far = transport_corners(s, turn, kCamera, DepthPolicy::constant(10.0));
  ASSERT_EQ(near.status, Status::ok);
  EXPECT_LT((near.corners - far.corners).norm(), 1e-6);
  EXPECT_GT((near.corners - s).norm(), 20.0);  // it did move: ~fx·tan(0.05) ≈ 30 px per corner
}

TEST(FeatureTransport, ACornerBehindTheCameraIsBadDepthNotAFoldedBox) {
  const CornerFeatures s = corner_features({200, 150, 320, 270});
  // The box was 0.3 m ahead; the camera has since moved 0.5 m forward, past it.
  const Pose past{Eigen::Vector3d(0.0, 0.0, -0.5), Eigen::Quaterniond::Identity()};
  const TransportResult r = transport_corners(s, past, kCamera, DepthPolicy::constant(0.3));
  EXPECT_EQ(r.status, Status::bad_depth);
  EXPECT_TRUE(r.corners.isZero());
  CornerFeatures nan = s;
  nan(3) = std::nan("");
  EXPECT_EQ(transport_corners(nan, Pose::identity(), kCamera, DepthPolicy::constant(0.3)).status,
            Status::non_finite_input);
}

}  // namespace
}  // namespace ildvs
