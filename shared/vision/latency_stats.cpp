#include "vision/latency_stats.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace ildvs::vision {

std::string_view to_string(Stage s) {
  switch (s) {
    case Stage::capture:
      return "capture";
    case Stage::inference:
      return "inference";
    case Stage::post:
      return "post";
    case Stage::publish:
      return "publish";
    case Stage::total:
      return "total";
  }
  return "unknown";
}

LatencyStats::LatencyStats(std::size_t capacity) : capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("latency stats: capacity must be >= 1");
  for (auto& r : rings_)
    r.samples.reserve(capacity);
}

void LatencyStats::add(Stage stage, std::int64_t ns) {
  Ring& r = rings_[static_cast<std::size_t>(stage)];
  if (r.samples.size() < capacity_) {
    r.samples.push_back(ns);
  } else {
    r.samples[r.next] = ns;
  }
  r.next = (r.next + 1) % capacity_;
}

StageSummary LatencyStats::summary(Stage stage) const {
  std::vector<std::int64_t> v = rings_[static_cast<std::size_t>(stage)].samples;
  StageSummary s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    // Nearest rank: the smallest sample with at least q of the samples at or below it.
    const auto rank = static_cast<std::size_t>(std::max(1.0, q * static_cast<double>(v.size()) + 0.999999));
    return static_cast<double>(v[std::min(rank, v.size()) - 1]) * 1e-6;
  };
  const std::size_t mid = v.size() / 2;
  s.median_ms =
      v.size() % 2 ? static_cast<double>(v[mid]) * 1e-6 : 0.5e-6 * static_cast<double>(v[mid - 1] + v[mid]);
  s.p99_ms = at(0.99);
  s.max_ms = static_cast<double>(v.back()) * 1e-6;
  return s;
}

std::string LatencyStats::report() const {
  std::string out;
  for (std::size_t i = 0; i < stage_count; ++i) {
    const StageSummary s = summary(static_cast<Stage>(i));
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%.*s %.2f/%.2f/%.2f ms", out.empty() ? "" : ", ",
                  static_cast<int>(to_string(static_cast<Stage>(i)).size()),
                  to_string(static_cast<Stage>(i)).data(), s.median_ms, s.p99_ms, s.max_ms);
    out += buf;
  }
  return out + " (median/p99/max)";
}

void LatencyStats::clear() {
  for (auto& r : rings_) {
    r.samples.clear();
    r.next = 0;
  }
}

}  // namespace ildvs::vision
