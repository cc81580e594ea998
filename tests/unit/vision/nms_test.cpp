#include "vision/nms.hpp"

#include <gtest/gtest.h>

namespace ildvs::vision {
namespace {

TEST(Iou, OfHalfOverlappingUnitSquaresIsOneThird) {
  EXPECT_NEAR(iou({0, 0, 2, 2}, {1, 0, 3, 2}), 2.0 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(iou({0, 0, 2, 2}, {0, 0, 2, 2}), 1.0);
  EXPECT_DOUBLE_EQ(iou({0, 0, 1, 1}, {2, 2, 3, 3}), 0.0);
  EXPECT_DOUBLE_EQ(iou({0, 0, 0, 1}, {0, 0, 1, 1}), 0.0);  // degenerate
}

TEST(Nms, KeepsTheMostConfidentOfAnOverlappingClusterAndDistantBoxes) {
  std::vector<Detection> d{
      {{0, 0, 10, 10}, 0, 0.6f},  // overlaps the 0.9 box by IoU 0.81
      {{1, 1, 11, 11}, 0, 0.9f},
      {{50, 50, 60, 60}, 0, 0.5f},  // far away
      {{0, 0, 10, 10}, 1, 0.4f},    // same place, other class
  };
  const auto kept = non_max_suppression(d, {0.45, true, 100});
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_FLOAT_EQ(kept[0].confidence, 0.9f);
  EXPECT_FLOAT_EQ(kept[1].confidence, 0.5f);
  EXPECT_EQ(kept[2].class_id, 1);

  const auto class_agnostic = non_max_suppression(d, {0.45, false, 100});
  EXPECT_EQ(class_agnostic.size(), 2u);
}

TEST(Nms, ThresholdIsExclusiveAndMaxDetectionsCaps) {
  // IoU exactly 1/3: kept at threshold 1/3 (only strictly greater suppresses), dropped just below it.
  std::vector<Detection> d{{{0, 0, 2, 2}, 0, 0.9f}, {{1, 0, 3, 2}, 0, 0.8f}};
  EXPECT_EQ(non_max_suppression(d, {1.0 / 3.0 + 1e-9, true, 100}).size(), 2u);
  EXPECT_EQ(non_max_suppression(d, {0.33, true, 100}).size(), 1u);
  EXPECT_EQ(non_max_suppression(d, {0.9, true, 1}).size(), 1u);
}

TEST(MostConfident, SortsStablyAndKeepsTheTopK) {
  const std::vector<Detection> in{
      {{0, 0, 1, 1}, 0, 0.2f}, {{0, 0, 1, 1}, 1, 0.9f}, {{0, 0, 1, 1}, 2, 0.2f}, {{0, 0, 1, 1}, 3, 0.5f}};
  auto out = most_confident(in, 3);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(out[0].class_id, 1);
  EXPECT_EQ(out[1].class_id, 3);
  EXPECT_EQ(out[2].class_id, 0);  // the first of the two 0.2s
  EXPECT_EQ(most_confident(in, 10).size(), 4u);
  EXPECT_TRUE(most_confident(in, 0).empty());
}

}  // namespace
}  // namespace ildvs::vision
