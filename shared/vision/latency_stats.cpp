#include "vision/latency_stats.hpp"

#include <cstdio>
#include <stdexcept>

#include "names/enum_names.hpp"
#include "stats/summary.hpp"

namespace ildvs::vision {

constexpr names::EnumName<Stage> stage_names[] = {{Stage::capture, "capture"},
                                                  {Stage::inference, "inference"},
                                                  {Stage::post, "post"},
                                                  {Stage::publish, "publish"},
                                                  {Stage::total, "total"}};
static_assert(names::enum_names_complete(stage_names, Stage::total));

std::string_view to_string(Stage s) {
  return names::enum_name(stage_names, s);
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
  const stats::Summary ns = stats::summarize(v);
  return {ns.count, ns.median * 1e-6, ns.p99 * 1e-6, ns.max * 1e-6};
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
