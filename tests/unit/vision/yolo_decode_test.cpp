// Synthetic output tensors of each YOLO layout, with one or two planted candidates whose boxes and scores are
// known, decoded through a letterbox or stretch mapping.
#include "vision/yolo_decode.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "support/box_near.hpp"

namespace ildvs::vision {
namespace {

constexpr int kClasses = 3;

TEST(YoloDecode, DarknetRowsAreNormalisedToTheNetInputAndScoredByTheBestClass) {
  // 3 candidates x (5 + 3): cx, cy, w, h (fractions of the 416 input), objectness, class scores.
  std::vector<float> t(3 * 8, 0.0f);
  const float row0[8] = {0.5f, 0.5f, 0.25f, 0.5f, 0.9f, 0.1f, 0.7f, 0.2f};  // class 1 at 0.7
  const float row2[8] = {0.1f, 0.1f, 0.1f, 0.1f, 0.9f, 0.1f, 0.1f, 0.2f};   // best 0.2: below threshold
  std::copy(row0, row0 + 8, t.begin());
  std::copy(row2, row2 + 8, t.begin() + 16);
  const auto view = make_tensor_view(t, {3, 8});
  // 832x416 source stretched into 416x416: x halves, y stays.
  const auto dets = decode_yolo(view, {YoloLayout::darknet, kClasses, 0.25f}, stretch(832, 416, 416, 416));
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].class_id, 1);
  EXPECT_FLOAT_EQ(dets[0].confidence, 0.7f);
  // net box: cx 208, cy 208, w 104, h 208 -> (156, 104, 260, 312); source x doubles.
  EXPECT_TRUE(test::box_near(dets[0].box, {312.0, 104.0, 520.0, 312.0}, 1e-4));
}

TEST(YoloDecode, Yolov5MultipliesObjectnessAndUndoesTheLetterbox) {
  // 1 x 2 x (5 + 3), pixels of a 640x640 input that letterboxes a 640x480 image (80 px bands).
  std::vector<float> t = {
      320.0f, 320.0f, 100.0f, 50.0f, 0.8f, 0.1f, 0.2f, 0.9f,  // class 2: 0.8 * 0.9 = 0.72
      100.0f, 100.0f, 20.0f,  20.0f, 0.3f, 0.9f, 0.0f, 0.0f,  // 0.27: below 0.3
  };
  const auto dets = decode_yolo(make_tensor_view(t, {1, 2, 8}), {YoloLayout::yolov5, kClasses, 0.3f},
                                letterbox(640, 480, 640, 640));
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].class_id, 2);
  EXPECT_NEAR(dets[0].confidence, 0.72f, 1e-6);
  // v_min: 295 - 80
  EXPECT_TRUE(test::box_near(dets[0].box, {270.0, 215.0, 370.0, 265.0}, 1e-4));
}

TEST(YoloDecode, Yolov8IsTransposedAndHasNoObjectness) {
  // 1 x (4 + 3) x 4 candidates: row f holds field f of every candidate.
  const int n = 4;
  std::vector<float> t(7 * n, 0.0f);
  const auto set = [&](int field, int cand, float v) { t[field * n + cand] = v; };
  set(0, 2, 200.0f);  // candidate 2: cx 200, cy 300, 40 x 60, class 0 at 0.66
  set(1, 2, 300.0f);
  set(2, 2, 40.0f);
  set(3, 2, 60.0f);
  set(4, 2, 0.66f);
  set(6, 3, 0.1f);  // candidate 3: class 2 at 0.1, below threshold
  const auto dets = decode_yolo(make_tensor_view(t, {1, 7, n}), {YoloLayout::yolov8, kClasses, 0.25f},
                                letterbox(640, 640, 640, 640));
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].class_id, 0);
  EXPECT_FLOAT_EQ(dets[0].confidence, 0.66f);
  EXPECT_TRUE(test::box_near(dets[0].box, {180.0, 270.0, 220.0, 330.0}, 1e-4));
}

TEST(YoloDecode, ShapeMismatchNamesLayoutAndShapes) {
  std::vector<float> t(84 * 10, 0.0f);
  const auto v8 = make_tensor_view(t, {1, 84, 10});
  EXPECT_NO_THROW(check_yolo_shape(v8, {YoloLayout::yolov8, 80, 0.25f}));
  try {
    check_yolo_shape(v8, {YoloLayout::yolov5, 80, 0.25f});
    FAIL() << "a yolov8 tensor must not pass as yolov5";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "yolov5 output must be 1 x N x 85 for 80 classes, got 1x84x10");
  }
  EXPECT_THROW(check_yolo_shape(v8, {YoloLayout::yolov8, 3, 0.25f}), std::invalid_argument);  // class count
  EXPECT_THROW(check_yolo_shape(v8, {YoloLayout::darknet, 80, 0.25f}), std::invalid_argument);
}

TEST(YoloDecode, NanScoresAreDropped) {
  std::vector<float> t = {0.5f, 0.5f, 0.1f, 0.1f, 1.0f, std::numeric_limits<float>::quiet_NaN(), 0.0f, 0.0f};
  EXPECT_TRUE(decode_yolo(make_tensor_view(t, {1, 8}), {YoloLayout::darknet, kClasses, 0.25f},
                          stretch(100, 100, 100, 100))
                  .empty());
}

TEST(YoloLayout, ParsesItsNames) {
  YoloLayout l{};
  EXPECT_TRUE(parse_yolo_layout("yolov8", l));
  EXPECT_EQ(l, YoloLayout::yolov8);
  EXPECT_FALSE(parse_yolo_layout("yolov7", l));
}

}  // namespace
}  // namespace ildvs::vision
