#include "stats/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ildvs::stats {
namespace {

template <class T>
double quantile_of(std::span<T> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto k = static_cast<std::ptrdiff_t>(nearest_rank(q, v.size()) - 1);
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return static_cast<double>(v[static_cast<std::size_t>(k)]);
}

template <class T>
Summary summary_of(std::span<T> v) {
  Summary s;
  s.count = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const std::size_t mid = v.size() / 2;
  s.median = v.size() % 2 ? static_cast<double>(v[mid])
                          : 0.5 * (static_cast<double>(v[mid - 1]) + static_cast<double>(v[mid]));
  s.p99 = static_cast<double>(v[nearest_rank(0.99, v.size()) - 1]);
  s.max = static_cast<double>(v.back());
  return s;
}

}  // namespace

std::size_t nearest_rank(double q, std::size_t n) noexcept {
  if (!(q > 0.0)) return 1;  // NaN too
  if (q >= 1.0) return n;
  // ceil(q n), less a hair so that q n a whole number in exact arithmetic (0.99 · 100) is not rounded up by
  // the binary representation of q.
  const double rank = std::ceil(q * static_cast<double>(n) - 1e-9);
  return std::clamp<std::size_t>(static_cast<std::size_t>(rank), 1, n);
}

double quantile(std::span<double> values, double q) {
  return quantile_of(values, q);
}
double quantile(std::span<std::int64_t> values, double q) {
  return quantile_of(values, q);
}
Summary summarize(std::span<double> values) {
  return summary_of(values);
}
Summary summarize(std::span<std::int64_t> values) {
  return summary_of(values);
}

}  // namespace ildvs::stats
