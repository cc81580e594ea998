// How many operator commands the controller takes per second (docs/design.md §5.5): a token bucket, so an
// operator's short bursts pass and a flood does not reach the RT thread's queue. Stops are never limited
// (the daemon sends them down their own lane before asking). Pure: the caller passes the clock.
#pragma once

#include <cstdint>

namespace ildvs::command {

struct RateLimit {
  double per_s = 20.0;  // sustained commands per second
  double burst = 10.0;  // commands admitted at once after a quiet spell
};

class CommandRateLimiter {
 public:
  explicit CommandRateLimiter(const RateLimit& limit) noexcept : limit_(limit), tokens_(limit.burst) {}

  // True when a command arriving at `now_ns` (monotonic) is within the limit; it then uses one token.
  bool admit(std::int64_t now_ns) noexcept;

 private:
  RateLimit limit_;
  double tokens_;
  std::int64_t last_ns_ = 0;
  bool started_ = false;
};

}  // namespace ildvs::command
