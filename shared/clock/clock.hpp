// The process clocks in nanoseconds, the one definition every process and library reads. Pure code never
// calls these: it takes the time as an argument, or a ClockFn so that tests can drive timeouts with a clock
// of their own.
#pragma once

#include <cstdint>
#include <ctime>
#include <limits>

namespace ildvs::clock {

using ClockFn = std::int64_t (*)() noexcept;

namespace detail {
inline std::int64_t clock_ns(clockid_t clock) noexcept {
  timespec ts{};
  clock_gettime(clock, &ts);  // vDSO: no system call, safe on the RT thread
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
}  // namespace detail

// later − earlier, saturated to the int64 range instead of wrapping: stamps from the wire can be anything
// (INT64_MIN included), and a wrapped difference would make an ancient sample look fresh. Pure arithmetic.
constexpr std::int64_t elapsed_ns(std::int64_t later, std::int64_t earlier) noexcept {
  std::int64_t d = 0;
  if (__builtin_sub_overflow(later, earlier, &d))
    return later > earlier ? std::numeric_limits<std::int64_t>::max()
                           : std::numeric_limits<std::int64_t>::min();
  return d;
}

// CLOCK_MONOTONIC: every stamp compared across threads and processes on this host (capture, reception,
// deadlines).
inline std::int64_t monotonic_ns() noexcept {
  return detail::clock_ns(CLOCK_MONOTONIC);
}

// CLOCK_REALTIME: only for stamps read by people or other hosts (logs, DDS source timestamps).
inline std::int64_t realtime_ns() noexcept {
  return detail::clock_ns(CLOCK_REALTIME);
}

}  // namespace ildvs::clock
