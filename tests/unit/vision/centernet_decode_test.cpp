#include "vision/centernet_decode.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "support/box_near.hpp"

namespace ildvs::vision {
namespace {

struct Heads {
  int c, h, w;
  std::vector<float> heat, dist;
  Heads(int classes, int height, int width)
      : c(classes),
        h(height),
        w(width),
        heat(classes * height * width, 0.0f),
        dist(4 * height * width, 0.0f) {}
  void score(int cls, int y, int x, float s) { heat[(cls * h + y) * w + x] = s; }
  void edges(int y, int x, float l, float t, float r, float b) {
    const int p = h * w;
    dist[y * w + x] = l;
    dist[p + y * w + x] = t;
    dist[2 * p + y * w + x] = r;
    dist[3 * p + y * w + x] = b;
  }
  TensorView heatmap() const { return make_tensor_view(heat, {1, c, h, w}); }
  TensorView distances() const { return make_tensor_view(dist, {1, 4, h, w}); }
};

TEST(CenterNetDecode, PeakBecomesBoxFromEdgeDistancesAtStride) {
  Heads heads(2, 8, 8);
  heads.score(1, 3, 5, 0.8f);  // peak of class 1 at cell (x 5, y 3) -> centre (20, 12) in a 32x32 input
  heads.score(1, 3, 4, 0.6f);  // its neighbour: not a peak
  heads.edges(3, 5, 4.0f, 2.0f, 6.0f, 8.0f);
  CenterNetParams p{2, 4, 0.3f, 100};
  const auto dets = decode_centernet(heads.heatmap(), heads.distances(), p, stretch(64, 32, 32, 32));
  ASSERT_EQ(dets.size(), 1u);
  EXPECT_EQ(dets[0].class_id, 1);
  EXPECT_FLOAT_EQ(dets[0].confidence, 0.8f);
  // net box (16, 10, 26, 20); source x doubles (64 px wide image stretched into 32).
  EXPECT_TRUE(test::box_near(dets[0].box, {32.0, 10.0, 52.0, 20.0}, 1e-5));
}

TEST(CenterNetDecode, PeaksArePerClassThresholdedSortedAndCapped) {
  Heads heads(2, 6, 6);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 6; ++x)
      heads.edges(y, x, 1, 1, 1, 1);
  }
  heads.score(0, 1, 1, 0.5f);
  heads.score(1, 1, 1, 0.9f);  // same cell, other class: both are peaks of their own class
  heads.score(0, 4, 4, 0.7f);
  heads.score(0, 4, 1, 0.29f);  // below threshold
  CenterNetParams p{2, 4, 0.3f, 100};
  const auto all = decode_centernet(heads.heatmap(), heads.distances(), p, stretch(24, 24, 24, 24));
  ASSERT_EQ(all.size(), 3u);
  EXPECT_FLOAT_EQ(all[0].confidence, 0.9f);
  EXPECT_FLOAT_EQ(all[1].confidence, 0.7f);
  EXPECT_FLOAT_EQ(all[2].confidence, 0.5f);
  p.max_candidates = 2;
  EXPECT_EQ(decode_centernet(heads.heatmap(), heads.distances(), p, stretch(24, 24, 24, 24)).size(), 2u);
}

TEST(CenterNetDecode, PlateauOfEqualScoresKeepsEveryCellLikeTheModelsMaxPool) {
  Heads heads(1, 4, 4);
  heads.score(0, 1, 1, 0.5f);
  heads.score(0, 1, 2, 0.5f);
  for (int x = 1; x <= 2; ++x)
    heads.edges(1, x, 2, 2, 2, 2);
  const auto dets =
      decode_centernet(heads.heatmap(), heads.distances(), {1, 4, 0.3f, 100}, stretch(16, 16, 16, 16));
  EXPECT_EQ(dets.size(), 2u);  // NMS downstream merges them
}

TEST(CenterNetDecode, RejectsMismatchedHeads) {
  Heads heads(2, 4, 4);
  std::vector<float> wrong(4 * 4 * 5, 0.0f);
  EXPECT_THROW(decode_centernet(heads.heatmap(), make_tensor_view(wrong, {1, 4, 4, 5}), {2, 4, 0.3f, 100},
                                stretch(16, 16, 16, 16)),
               std::invalid_argument);
  EXPECT_THROW(check_centernet_shapes(heads.heatmap(), heads.distances(), {80, 4, 0.3f, 100}),
               std::invalid_argument);
}

}  // namespace
}  // namespace ildvs::vision
