#include "vision/latency_stats.hpp"

#include <gtest/gtest.h>

namespace ildvs::vision {
namespace {

TEST(LatencyStats, MedianP99AndMaxOfHeldSamples) {
  LatencyStats s(1000);
  for (int i = 1; i <= 100; ++i)
    s.add(Stage::inference, i * 1'000'000LL);  // 1..100 ms
  const StageSummary r = s.summary(Stage::inference);
  EXPECT_EQ(r.count, 100u);
  EXPECT_DOUBLE_EQ(r.median_ms, 50.5);
  EXPECT_DOUBLE_EQ(r.p99_ms, 99.0);
  EXPECT_DOUBLE_EQ(r.max_ms, 100.0);
  EXPECT_EQ(s.summary(Stage::capture).count, 0u);
}

TEST(LatencyStats, KeepsOnlyTheLatestCapacitySamples) {
  LatencyStats s(3);
  for (int ms : {100, 100, 1, 2, 3})
    s.add(Stage::post, ms * 1'000'000LL);
  const StageSummary r = s.summary(Stage::post);
  EXPECT_EQ(r.count, 3u);
  EXPECT_DOUBLE_EQ(r.max_ms, 3.0);
  EXPECT_DOUBLE_EQ(r.median_ms, 2.0);
}

}  // namespace
}  // namespace ildvs::vision
