// Timing statistics of the control loop without allocation: log-linear histograms (64 sub-buckets per power
// of two, ≤ 1.6 % relative resolution, nanoseconds up to ~1 min) for the wake-up latency, the period, the
// compute time of the controller step and of the whole cycle. Status gets the percentiles of the last
// complete one-second window; the totals since start are reported at exit (the benchmark reads them).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>

#include "stats/summary.hpp"

namespace ildvs::controld {

class LogHistogram {
 public:
  static constexpr int sub_bits = 6;
  static constexpr int sub = 1 << sub_bits;
  static constexpr int buckets = sub + (36 - sub_bits) * sub;

  void record(std::int64_t value_ns) noexcept {
    const std::uint64_t v = value_ns < 0 ? 0 : static_cast<std::uint64_t>(value_ns);
    ++counts_[index(v)];
    ++total_;
    max_ = std::max(max_, v);
  }
  void clear() noexcept {
    counts_.fill(0);
    total_ = 0;
    max_ = 0;
  }
  std::uint64_t count() const { return total_; }
  std::int64_t max() const { return static_cast<std::int64_t>(max_); }
  // The q-quantile by nearest rank (stats::nearest_rank, the definition of every other report): the middle of
  // the bucket holding it (at most 0.8 % off), never above the maximum seen.
  std::int64_t quantile(double q) const noexcept {
    if (total_ == 0) return 0;
    const std::uint64_t target = stats::nearest_rank(q, total_);
    std::uint64_t seen = 0;
    for (int i = 0; i < buckets; ++i) {
      seen += counts_[i];
      if (seen >= target)
        return std::min<std::int64_t>((lower(i) + upper(i)) / 2, static_cast<std::int64_t>(max_));
    }
    return static_cast<std::int64_t>(max_);
  }

 private:
  static int index(std::uint64_t v) noexcept {
    if (v < sub) return static_cast<int>(v);
    const int e = static_cast<int>(std::bit_width(v)) - 1;  // ≥ sub_bits
    const int shift = e - sub_bits;
    const int i = sub + shift * sub + static_cast<int>((v >> shift) - sub);
    return std::min(i, buckets - 1);
  }
  static std::int64_t lower(int i) noexcept {
    if (i < sub) return i;
    const int shift = (i - sub) / sub;
    const std::int64_t mantissa = sub + (i - sub) % sub;
    return mantissa << shift;
  }
  static std::int64_t upper(int i) noexcept {
    if (i < sub) return i;
    const int shift = (i - sub) / sub;
    const std::int64_t mantissa = sub + (i - sub) % sub;
    return ((mantissa + 1) << shift) - 1;
  }

  std::array<std::uint64_t, buckets> counts_{};
  std::uint64_t total_ = 0;
  std::uint64_t max_ = 0;
};

struct Percentiles {
  double p50_us = 0.0;
  double p99_us = 0.0;
  double max_us = 0.0;
};

inline Percentiles percentiles(const LogHistogram& h) {
  return {static_cast<double>(h.quantile(0.5)) * 1e-3, static_cast<double>(h.quantile(0.99)) * 1e-3,
          static_cast<double>(h.max()) * 1e-3};
}

// One measured quantity: the current window, the last complete window and the total since start.
class TimingSeries {
 public:
  void record(std::int64_t ns) noexcept {
    window_.record(ns);
    total_.record(ns);
  }
  // Closes the window: its percentiles become last_window().
  void roll() noexcept {
    last_ = percentiles(window_);
    window_.clear();
  }
  const Percentiles& last_window() const { return last_; }
  const LogHistogram& total() const { return total_; }

 private:
  LogHistogram window_;
  LogHistogram total_;
  Percentiles last_;
};

struct LoopStats {
  TimingSeries latency;     // wake-up latency
  TimingSeries period;      // time between cycle starts
  TimingSeries step;        // the controller step: law + NODE + gate
  TimingSeries servo_step;  // the same, only the cycles that servoed (the full law + NODE + gate path)
  TimingSeries cycle;       // the whole cycle body: inputs, bus, step, status
};

}  // namespace ildvs::controld
