// Percentiles of measured samples, one definition for every report (loop timing, perception stages, bus
// round trips, DDS latency): the nearest rank, so that a reported p99 is a value that occurred, with the
// median of an even count the mean of the two middle values.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace ildvs::stats {

// The 1-based rank of the q-quantile among n sorted values by nearest rank: the smallest rank with at least
// q of the values at or below it; 1 for q ≤ 0, n for q ≥ 1. n ≥ 1. Also what a histogram counts up to.
std::size_t nearest_rank(double q, std::size_t n) noexcept;

// The q-quantile of `values` by nearest rank; NaN when empty. Reorders `values`.
double quantile(std::span<double> values, double q);
double quantile(std::span<std::int64_t> values, double q);

struct Summary {
  std::size_t count = 0;
  double median = 0.0;  // 0 for no values, as p99 and max
  double p99 = 0.0;
  double max = 0.0;
};
// Count, median, 99th percentile and maximum, in the values' unit. Reorders `values`.
Summary summarize(std::span<double> values);
Summary summarize(std::span<std::int64_t> values);

}  // namespace ildvs::stats
