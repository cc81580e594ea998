#include "dds/rate_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ildvs::dds {

void RateMonitor::add(std::int64_t arrival_ns, std::uint64_t seq) {
  arrivals_.push_back(arrival_ns);
  while (arrivals_.size() > window_ + 1)
    arrivals_.pop_front();
  ++totals_.total_samples;
  if (have_seq_) {
    if (seq > last_seq_ + 1) {
      ++totals_.gaps;
      totals_.missing += seq - last_seq_ - 1;
    } else if (seq <= last_seq_) {
      ++totals_.out_of_order;
    }
  }
  have_seq_ = true;
  last_seq_ = seq;
}

RateReport RateMonitor::report() const {
  RateReport r = totals_;
  r.samples = arrivals_.size();
  if (arrivals_.size() < 2) return r;
  const std::size_t n = arrivals_.size() - 1;
  double sum = 0.0, lo = INFINITY, hi = -INFINITY;
  for (std::size_t i = 1; i < arrivals_.size(); ++i) {
    const double p = static_cast<double>(arrivals_[i] - arrivals_[i - 1]) * 1e-6;
    sum += p;
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  }
  const double mean = sum / static_cast<double>(n);
  double var = 0.0;
  for (std::size_t i = 1; i < arrivals_.size(); ++i) {
    const double d = static_cast<double>(arrivals_[i] - arrivals_[i - 1]) * 1e-6 - mean;
    var += d * d;
  }
  r.mean_period_ms = mean;
  r.jitter_ms = std::sqrt(var / static_cast<double>(n));
  r.min_period_ms = lo;
  r.max_period_ms = hi;
  r.rate_hz = mean > 0 ? 1000.0 / mean : 0.0;
  return r;
}

std::string format_report(const RateReport& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "rate %.2f Hz  period %.3f ms  jitter %.3f ms  min %.3f max %.3f ms  samples %llu  gaps %llu "
                "(%llu missing)%s",
                r.rate_hz, r.mean_period_ms, r.jitter_ms, r.min_period_ms, r.max_period_ms,
                static_cast<unsigned long long>(r.total_samples), static_cast<unsigned long long>(r.gaps),
                static_cast<unsigned long long>(r.missing),
                r.out_of_order ? ("  out of order " + std::to_string(r.out_of_order)).c_str() : "");
  return buf;
}

}  // namespace ildvs::dds
