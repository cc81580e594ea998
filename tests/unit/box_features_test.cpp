// Box squaring, corner and NODE features (docs/design.md §3.1) and the moving-average filter.
#include "core/box_features.hpp"

#include <gtest/gtest.h>

#include "core/moving_average.hpp"
#include "test_helpers.hpp"

namespace ildvs {
namespace {

TEST(Square, KeepsTheCentreAndTakesTheLongerSide) {
  const Box s = square(Box{100, 200, 160, 300});  // 60 × 100
  EXPECT_DOUBLE_EQ(s.u_min, 80);
  EXPECT_DOUBLE_EQ(s.u_max, 180);
  EXPECT_DOUBLE_EQ(s.v_min, 200);
  EXPECT_DOUBLE_EQ(s.v_max, 300);
  const Box wide = square(Box{0, 0, 40, 10});
  EXPECT_DOUBLE_EQ(wide.v_min, -15);
  EXPECT_DOUBLE_EQ(wide.v_max, 25);
  EXPECT_DOUBLE_EQ(wide.width(), wide.height());
}

TEST(CornerFeatures, AreOrderedC1ToC4AndInvertible) {
  const Box b{10, 20, 30, 50};
  const CornerFeatures s = corner_features(b);
  CornerFeatures expected;
  expected << 10, 20, 10, 50, 30, 50, 30, 20;
  EXPECT_EQ(s, expected);
  const Box back = box_from_corners(s);
  EXPECT_EQ(back.u_min, 10);
  EXPECT_EQ(back.v_min, 20);
  EXPECT_EQ(back.u_max, 30);
  EXPECT_EQ(back.v_max, 50);
}

TEST(NodeFeatures, AreScaledToPercentOfTheImage) {
  const NodeFeatures f = node_features(Box{64, 48, 320, 240}, 640, 480);
  EXPECT_TRUE(f.isApprox(NodeFeatures(10, 10, 50, 50)));
}

TEST(BoxValidity, RejectsEmptyInvertedAndNonFiniteBoxes) {
  EXPECT_TRUE(is_valid(Box{0, 0, 1, 1}));
  EXPECT_FALSE(is_valid(Box{0, 0, 0, 1}));
  EXPECT_FALSE(is_valid(Box{5, 0, 1, 1}));
  EXPECT_FALSE(is_valid(Box{0, std::nan(""), 1, 1}));
}

TEST(MovingAverage, AveragesTheLastWindowSamples) {
  MovingAverage<2, 8> f;
  ASSERT_EQ(f.set_window(3), Status::ok);
  EXPECT_TRUE(f.empty());
  EXPECT_TRUE(f.mean().isZero());
  f.push({1, 10});
  EXPECT_TRUE(f.mean().isApprox(Eigen::Vector2d(1, 10)));
  f.push({2, 20});
  f.push({3, 30});
  EXPECT_TRUE(f.full());
  EXPECT_TRUE(f.mean().isApprox(Eigen::Vector2d(2, 20)));
  f.push({10, 100});  // drops (1, 10)
  EXPECT_EQ(f.size(), 3u);
  EXPECT_TRUE(f.mean().isApprox(Eigen::Vector2d(5, 50)));
  f.reset();
  EXPECT_TRUE(f.empty());
  f.push({4, 4});
  EXPECT_TRUE(f.mean().isApprox(Eigen::Vector2d(4, 4)));
}

TEST(MovingAverage, DoesNotDriftOverMillionsOfSamples) {
  // Large values followed by small ones expose a running sum that is never re-summed.
  MovingAverage<1, 64> f;
  ASSERT_EQ(f.set_window(50), Status::ok);
  for (int i = 0; i < 50; ++i)
    f.push(Eigen::Matrix<double, 1, 1>(1e12));
  test::Random rng(50);
  double exact = 0.0;
  std::vector<double> last;
  for (int i = 0; i < 1'000'017; ++i) {  // not a multiple of the window: ends between re-sums
    const double x = rng.uniform(0.0, 1.0);
    f.push(Eigen::Matrix<double, 1, 1>(x));
    last.push_back(x);
  }
  for (std::size_t i = last.size() - 50; i < last.size(); ++i)
    exact += last[i];
  EXPECT_NEAR(f.mean()(0), exact / 50, 1e-12);
}

TEST(MovingAverage, RefusesWindowsOutsideItsCapacity) {
  MovingAverage<8, 16> f;
  EXPECT_EQ(f.window(), 16u);
  ASSERT_EQ(f.set_window(4), Status::ok);
  EXPECT_EQ(f.set_window(0), Status::invalid_parameters);
  EXPECT_EQ(f.set_window(17), Status::invalid_parameters);
  EXPECT_EQ(f.set_window(static_cast<std::size_t>(-1)), Status::invalid_parameters);
  EXPECT_EQ(f.window(), 4u) << "a refused window leaves the filter as it was";
  EXPECT_EQ(f.set_window(16), Status::ok);
  EXPECT_EQ(f.window(), 16u);
  EXPECT_TRUE(f.empty());
  static_assert(!MovingAverage<8, 16>::is_valid_window(0) && MovingAverage<8, 16>::is_valid_window(1));
}

}  // namespace
}  // namespace ildvs
