#include "vision/feature_pipeline.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ildvs::vision {
namespace {

TrackUpdate seen(TrackState s, Box b) {
  return {s, Detection{b, 41, 0.9f}, 0, 1};
}

TEST(FeaturePipeline, SquaresTheBoxAndGivesCornersInC1toC4Order) {
  FeaturePipeline p({50, 640, 480});
  const Features f = p.update(seen(TrackState::acquired, {100, 200, 160, 240}), 0);  // 60 x 40 -> 60 x 60
  ASSERT_TRUE(f.valid);
  EXPECT_DOUBLE_EQ(f.squared.v_min, 190.0);
  EXPECT_DOUBLE_EQ(f.squared.v_max, 250.0);
  CornerFeatures expected;
  expected << 100, 190, 100, 250, 160, 250, 160, 190;
  EXPECT_TRUE(f.corners.isApprox(expected, 1e-12)) << f.corners.transpose();
  EXPECT_NEAR(f.node(0), 100.0 * 100 / 640, 1e-12);
  EXPECT_NEAR(f.node(1), 100.0 * 190 / 480, 1e-12);
  EXPECT_NEAR(f.node(2), 100.0 * 160 / 640, 1e-12);
  EXPECT_NEAR(f.node(3), 100.0 * 250 / 480, 1e-12);
  EXPECT_EQ(f.frames_in_filter, 1u);
}

TEST(FeaturePipeline, AveragesTheLastNSquaredBoxes) {
  FeaturePipeline p({3, 640, 480});
  p.update(seen(TrackState::acquired, {0, 0, 10, 10}), 0);
  p.update(seen(TrackState::tracking, {10, 0, 20, 10}), 0);
  Features f = p.update(seen(TrackState::tracking, {20, 0, 30, 10}), 0);
  EXPECT_NEAR(f.corners(0), 10.0, 1e-12);  // mean of u_min 0, 10, 20
  EXPECT_EQ(f.frames_in_filter, 3u);
  f = p.update(seen(TrackState::tracking, {30, 0, 40, 10}), 0);  // window 3: 10, 20, 30
  EXPECT_NEAR(f.corners(0), 20.0, 1e-12);
  EXPECT_NEAR(f.corners(4), 30.0, 1e-12);  // C3 u = mean u_max
  EXPECT_EQ(f.frames_in_filter, 3u);
}

TEST(FeaturePipeline, MissedFrameKeepsTheFilterAndIsInvalid) {
  FeaturePipeline p({50, 640, 480});
  p.update(seen(TrackState::acquired, {0, 0, 10, 10}), 0);
  const Features missed = p.update({TrackState::missed, std::nullopt, 1, 1}, 0);
  EXPECT_FALSE(missed.valid);
  EXPECT_EQ(missed.frames_in_filter, 1u);
  EXPECT_NEAR(missed.corners(4), 10.0, 1e-12);
  const Features back = p.update(seen(TrackState::tracking, {20, 0, 30, 10}), 0);
  EXPECT_EQ(back.frames_in_filter, 2u);
  EXPECT_NEAR(back.corners(0), 10.0, 1e-12);
}

TEST(FeaturePipeline, LossAndNewAcquisitionRestartTheFilter) {
  FeaturePipeline p({50, 640, 480});
  p.update(seen(TrackState::acquired, {0, 0, 10, 10}), 0);
  p.update(seen(TrackState::tracking, {0, 0, 10, 10}), 0);
  const Features lost = p.update({TrackState::lost, std::nullopt, 5, 1}, 0);
  EXPECT_FALSE(lost.valid);
  EXPECT_EQ(lost.frames_in_filter, 0u);
  EXPECT_TRUE(lost.corners.isZero());
  const Features fresh = p.update(seen(TrackState::acquired, {100, 100, 110, 110}), 0);
  EXPECT_EQ(fresh.frames_in_filter, 1u);
  EXPECT_NEAR(fresh.corners(0), 100.0, 1e-12);  // nothing of the old target averaged in
}

TEST(FeaturePipeline, ReportsTheMeanCaptureTimeOfTheDetectionsItAverages) {
  // A box moving at a constant rate: the window's mean is the box at the window's mean capture time, which
  // is what the controller predicts forward from.
  FeaturePipeline p({3, 640, 480});
  const std::int64_t t0 = 5'000'000'000'000;  // a monotonic clock days after boot
  p.update(seen(TrackState::acquired, {0, 0, 10, 10}), t0);
  Features f = p.update(seen(TrackState::tracking, {10, 0, 20, 10}), t0 + 33'000'000);
  EXPECT_EQ(f.filtered_capture_ns, t0 + 16'500'000);
  f = p.update({TrackState::missed, std::nullopt, 1, 1}, t0 + 66'000'000);  // a miss adds no time
  EXPECT_EQ(f.filtered_capture_ns, t0 + 16'500'000);
  p.update(seen(TrackState::tracking, {20, 0, 30, 10}), t0 + 99'000'000);
  f = p.update(seen(TrackState::tracking, {30, 0, 40, 10}), t0 + 132'000'000);  // window: 33, 99, 132 ms
  EXPECT_EQ(f.filtered_capture_ns, t0 + 88'000'000);
  EXPECT_NEAR(f.corners(0), 20.0, 1e-12);
  const Features lost = p.update({TrackState::lost, std::nullopt, 5, 1}, t0 + 165'000'000);
  EXPECT_EQ(lost.filtered_capture_ns, 0);
}

TEST(FeaturePipeline, RejectsBadWindowAndImageSize) {
  EXPECT_THROW(FeaturePipeline({0, 640, 480}), std::invalid_argument);
  EXPECT_THROW(FeaturePipeline({100000, 640, 480}), std::invalid_argument);
  EXPECT_THROW(FeaturePipeline({50, 0, 480}), std::invalid_argument);
}

// The core's moving average refuses the window without throwing; the pipeline turns that into the error its
// callers have always reported.
TEST(FeaturePipeline, NamesTheBadWindowAndTheFiltersCapacity) {
  try {
    FeaturePipeline({513, 640, 480});
    FAIL() << "a window above the capacity was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "moving-average window 513 outside 1..512");
  }
  EXPECT_NO_THROW(FeaturePipeline({512, 640, 480}));
}

}  // namespace
}  // namespace ildvs::vision
