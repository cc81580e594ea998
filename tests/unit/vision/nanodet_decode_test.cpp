#include "vision/nanodet_decode.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace ildvs::vision {
namespace {

// One 1 x (C + 4 (R + 1)) x H x W head, all class logits very negative (score ~0) and flat bin logits.
struct Head {
  int c, r, h, w;
  std::vector<float> data;
  Head(int classes, int reg_max, int height, int width)
      : c(classes),
        r(reg_max),
        h(height),
        w(width),
        data((classes + 4 * (reg_max + 1)) * height * width, 0.0f) {
    for (int i = 0; i < c * h * w; ++i)
      data[i] = -20.0f;
  }
  float& at(int channel, int y, int x) { return data[(channel * h + y) * w + x]; }
  void score(int cls, int y, int x, float s) { at(cls, y, x) = std::log(s / (1.0f - s)); }
  // A sharp distribution on one bin per edge: distance = that bin (times the stride).
  void bins(int y, int x, std::array<int, 4> edge_bins) {
    for (int e = 0; e < 4; ++e)
      at(c + e * (r + 1) + edge_bins[e], y, x) = 30.0f;
  }
  TensorView view() const { return make_tensor_view(data, {1, c + 4 * (r + 1), h, w}); }
};

TEST(NanoDetDecode, ExpectedBinIsTheSoftmaxMean) {
  const std::vector<float> flat(5, 1.0f);
  EXPECT_NEAR(expected_bin(flat.data(), 5, 1), 2.0, 1e-12);  // uniform over 0..4
  // Two equal bins 1 and 3 (logit log 1), the others ~0 weight: mean 2. Strided as in a head (step 2).
  const std::vector<float> strided{-50, 9, 0, 9, -50, 9, 0, 9, -50, 9};
  EXPECT_NEAR(expected_bin(strided.data(), 5, 2), 2.0, 1e-9);
  // logits log(1), log(3) over bins 0, 1: weights 1/4, 3/4 -> 0.75.
  const std::vector<float> two{0.0f, std::log(3.0f)};
  EXPECT_NEAR(expected_bin(two.data(), 2, 1), 0.75, 1e-6);
}

TEST(NanoDetDecode, CellBecomesBoxFromBinDistancesAroundItsCentre) {
  Head head(3, 7, 4, 4);          // a 32 x 32 input at stride 8
  head.score(2, 1, 3, 0.8f);      // cell (x 3, y 1): centre (28, 12)
  head.score(0, 1, 3, 0.5f);      // a weaker class of the same cell is not a second candidate
  head.bins(1, 3, {2, 1, 0, 2});  // l 16, t 8, r 0, b 16 net pixels
  const NanoDetParams p{3, 7, 0.3f, 100};
  const auto dets = decode_nanodet({{head.view(), 8}}, p, stretch(64, 32, 32, 32));  // source 2x wider
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].class_id, 2);
  EXPECT_NEAR(dets[0].confidence, 0.8f, 1e-5);
  EXPECT_NEAR(dets[0].box.u_min, (28 - 16) * 2.0, 1e-6);
  EXPECT_NEAR(dets[0].box.v_min, 12 - 8, 1e-6);
  EXPECT_NEAR(dets[0].box.u_max, 28 * 2.0, 1e-6);
  EXPECT_NEAR(dets[0].box.v_max, 12 + 16, 1e-6);
}

TEST(NanoDetDecode, SoftDistributionGivesFractionalDistance) {
  Head head(1, 3, 4, 4);
  head.score(0, 2, 2, 0.9f);  // centre (20, 20) at stride 8
  // Left edge: bins 1 and 2 equally likely -> 1.5 bins = 12 px; the other edges sharp on bin 1 -> 8 px.
  for (int e = 0; e < 4; ++e)
    head.at(1 + e * 4 + 1, 2, 2) = 30.0f;
  head.at(1 + 2, 2, 2) = 30.0f;
  const auto dets = decode_nanodet({{head.view(), 8}}, {1, 3, 0.3f, 100}, stretch(32, 32, 32, 32));
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_NEAR(dets[0].box.u_min, 20 - 12, 1e-4);
  EXPECT_NEAR(dets[0].box.v_min, 20 - 8, 1e-4);
  EXPECT_NEAR(dets[0].box.u_max, 20 + 8, 1e-4);
  EXPECT_NEAR(dets[0].box.v_max, 20 + 8, 1e-4);
}

TEST(NanoDetDecode, HeadsOfEveryStrideMostConfidentFirstAndCapped) {
  Head fine(1, 3, 4, 4), coarse(1, 3, 2, 2);  // strides 8 and 16 of a 32 x 32 input
  fine.score(0, 0, 0, 0.4f);
  fine.bins(0, 0, {0, 0, 1, 1});
  coarse.score(0, 1, 1, 0.9f);  // centre (24, 24)
  coarse.bins(1, 1, {1, 1, 0, 0});
  fine.score(0, 3, 3, 0.2f);  // below the threshold
  fine.bins(3, 3, {1, 1, 1, 1});
  const auto m = stretch(32, 32, 32, 32);
  auto dets = decode_nanodet({{fine.view(), 8}, {coarse.view(), 16}}, {1, 3, 0.3f, 100}, m);
  ASSERT_EQ(dets.size(), 2u);
  EXPECT_NEAR(dets[0].confidence, 0.9f, 1e-5);
  EXPECT_NEAR(dets[0].box.u_min, 24 - 16, 1e-4);
  EXPECT_NEAR(dets[1].confidence, 0.4f, 1e-5);
  EXPECT_NEAR(dets[1].box.u_max, 4 + 8, 1e-4);
  dets = decode_nanodet({{fine.view(), 8}, {coarse.view(), 16}}, {1, 3, 0.3f, 1}, m);
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_NEAR(dets[0].confidence, 0.9f, 1e-5);
}

TEST(NanoDetDecode, ScoreExactlyAtTheThresholdIsKept) {
  Head head(1, 3, 2, 2);
  head.score(0, 0, 0, 0.5f);  // logit 0
  head.bins(0, 0, {1, 1, 1, 1});
  EXPECT_EQ(decode_nanodet({{head.view(), 8}}, {1, 3, 0.5f, 100}, stretch(16, 16, 16, 16)).size(), 1u);
  EXPECT_TRUE(decode_nanodet({{head.view(), 8}}, {1, 3, 0.51f, 100}, stretch(16, 16, 16, 16)).empty());
}

TEST(NanoDetDecode, LetterboxPaddingIsRemoved) {
  Head head(1, 3, 4, 4);      // 32 x 32 input; a 64 x 32 source letterboxed: scale 0.5, 8 px bars above/below
  head.score(0, 1, 1, 0.7f);  // centre (12, 12)
  head.bins(1, 1, {1, 1, 1, 1});  // net box (4, 4, 20, 20)
  const auto dets = decode_nanodet({{head.view(), 8}}, {1, 3, 0.3f, 100}, letterbox(64, 32, 32, 32));
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_NEAR(dets[0].box.u_min, 4 * 2.0, 1e-6);
  EXPECT_NEAR(dets[0].box.u_max, 20 * 2.0, 1e-6);
  EXPECT_NEAR(dets[0].box.v_min, 0.0, 1e-6);  // (4 - 8) / 0.5 clamped to the image
  EXPECT_NEAR(dets[0].box.v_max, (20 - 8) * 2.0, 1e-6);
}

TEST(NanoDetDecode, WrongShapesAreRejectedNamingTheHead) {
  Head good(2, 3, 2, 2);
  const std::vector<float> wrong(2 * 2 * 17, 0.0f);  // 17 channels, not 2 + 16 = 18
  const auto bad = make_tensor_view(wrong, {1, 17, 2, 2});
  try {
    decode_nanodet({{good.view(), 8}, {bad, 16}}, {2, 3, 0.3f, 100}, stretch(16, 16, 16, 16));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("nanodet head 1 must be 1x18xHxW"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1x17x2x2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_nanodet_heads({{good.view(), 0}}, {2, 3, 0.3f, 100}), std::invalid_argument);
  EXPECT_THROW(check_nanodet_heads({}, {2, 3, 0.3f, 100}), std::invalid_argument);
  EXPECT_THROW(check_nanodet_heads({{good.view(), 8}}, {2, 0, 0.3f, 100}), std::invalid_argument);
  EXPECT_NO_THROW(check_nanodet_heads({{good.view(), 8}}, {2, 3, 0.3f, 100}));
}

}  // namespace
}  // namespace ildvs::vision
