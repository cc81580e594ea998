#include "command/rate_limit.hpp"

#include <algorithm>

namespace ildvs::command {

bool CommandRateLimiter::admit(std::int64_t now_ns) noexcept {
  if (started_ && now_ns > last_ns_) {
    tokens_ = std::min(limit_.burst, tokens_ + static_cast<double>(now_ns - last_ns_) * 1e-9 * limit_.per_s);
  }
  // A clock that went backwards refills nothing (and never drains the bucket).
  if (!started_ || now_ns > last_ns_) last_ns_ = now_ns;
  started_ = true;
  if (tokens_ < 1.0) return false;
  tokens_ -= 1.0;
  return true;
}

}  // namespace ildvs::command
