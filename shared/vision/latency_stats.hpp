// Per-stage latency accounting of the perception loop (capture, inference, post-processing, publish): the
// last `capacity` samples of each stage, summarised as median, 99th percentile and maximum.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ildvs::vision {

enum class Stage : std::uint8_t { capture, inference, post, publish, total };
inline constexpr std::size_t stage_count = 5;
std::string_view to_string(Stage stage);

struct StageSummary {
  std::size_t count = 0;  // samples held
  double median_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
};

class LatencyStats {
 public:
  explicit LatencyStats(std::size_t capacity = 1024);

  void add(Stage stage, std::int64_t nanoseconds);
  StageSummary summary(Stage stage) const;
  // "capture 1.2/3.4/5.0 ms, inference ..." (median/p99/max), for logs.
  std::string report() const;
  void clear();

 private:
  struct Ring {
    std::vector<std::int64_t> samples;
    std::size_t next = 0;
  };
  std::size_t capacity_;
  std::array<Ring, stage_count> rings_;
};

}  // namespace ildvs::vision
