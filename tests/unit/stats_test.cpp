// shared/stats: the nearest-rank percentile every timing report uses, on empty, single and known samples.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "stats/summary.hpp"

namespace ildvs::stats {
namespace {

TEST(NearestRank, IsTheSmallestRankWithAtLeastQAtOrBelow) {
  EXPECT_EQ(nearest_rank(0.5, 100), 50u);
  EXPECT_EQ(nearest_rank(0.99, 100), 99u);  // 0.99 · 100 is 99 exactly, not rounded up to 100
  EXPECT_EQ(nearest_rank(0.5, 101), 51u);
  EXPECT_EQ(nearest_rank(0.9, 7), 7u);  // 6.3 → 7
  EXPECT_EQ(nearest_rank(0.0, 10), 1u);
  EXPECT_EQ(nearest_rank(-1.0, 10), 1u);
  EXPECT_EQ(nearest_rank(1.0, 10), 10u);
  EXPECT_EQ(nearest_rank(2.0, 10), 10u);
  EXPECT_EQ(nearest_rank(std::nan(""), 10), 1u);
  EXPECT_EQ(nearest_rank(0.3, 1), 1u);
}

TEST(Quantile, OfNothingIsNaN) {
  std::vector<double> none;
  EXPECT_TRUE(std::isnan(quantile(none, 0.5)));
}

TEST(Quantile, OfOneValueIsThatValueAtEveryQ) {
  for (const double q : {0.0, 0.5, 0.99, 1.0}) {
    std::vector<std::int64_t> one{42};
    EXPECT_EQ(quantile(one, q), 42.0) << q;
  }
}

TEST(Quantile, KnownQuantilesOfShuffledValues) {
  std::vector<double> v;
  for (int i = 0; i < 100; ++i)
    v.push_back(static_cast<double>((i * 37) % 100 + 1));  // 1..100, shuffled
  EXPECT_EQ(quantile(v, 0.5), 50.0);
  EXPECT_EQ(quantile(v, 0.99), 99.0);
  EXPECT_EQ(quantile(v, 0.999), 100.0);
  EXPECT_EQ(quantile(v, 0.01), 1.0);
  EXPECT_EQ(quantile(v, 1.0), 100.0);
  EXPECT_EQ(quantile(v, 0.0), 1.0);
}

TEST(Summary, OfNothingIsZeros) {
  std::vector<double> none;
  const Summary s = summarize(none);
  EXPECT_EQ(s.count, 0u);
  EXPECT_EQ(s.median, 0.0);
  EXPECT_EQ(s.p99, 0.0);
  EXPECT_EQ(s.max, 0.0);
}

TEST(Summary, MedianOfAnEvenCountIsTheMeanOfTheMiddleTwo) {
  std::vector<std::int64_t> v{4, 1, 3, 2};
  const Summary s = summarize(v);
  EXPECT_EQ(s.count, 4u);
  EXPECT_EQ(s.median, 2.5);
  EXPECT_EQ(s.p99, 4.0);
  EXPECT_EQ(s.max, 4.0);
  std::vector<std::int64_t> odd{5, 1, 3};
  EXPECT_EQ(summarize(odd).median, 3.0);
}

TEST(Summary, P99OfAThousandValuesIsTheNineHundredNinetiethValue) {
  std::vector<double> v;
  for (int i = 1000; i >= 1; --i)
    v.push_back(i * 0.5);
  const Summary s = summarize(v);
  EXPECT_EQ(s.median, 250.25);  // (500 + 501) / 2 · 0.5
  EXPECT_EQ(s.p99, 495.0);
  EXPECT_EQ(s.max, 500.0);
}

}  // namespace
}  // namespace ildvs::stats
