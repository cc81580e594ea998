// The process clocks in nanoseconds, the one definition every process and library reads. Pure code never
// calls these: it takes the time as an argument, or a ClockFn so that tests can drive timeouts with a clock
// of their own.
#pragma once

#include <cstdint>
#include <ctime>

namespace ildvs {

using ClockFn = std::int64_t (*)() noexcept;

namespace detail {
inline std::int64_t clock_ns(clockid_t clock) noexcept {
  timespec ts{};
  clock_gettime(clock, &ts);  // vDSO: no system call, safe on the RT thread
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}
}  // namespace detail

// CLOCK_MONOTONIC: every stamp compared across threads and processes on this host (capture, reception,
// deadlines).
inline std::int64_t monotonic_ns() noexcept {
  return detail::clock_ns(CLOCK_MONOTONIC);
}

// CLOCK_REALTIME: only for stamps read by people or other hosts (logs, DDS source timestamps).
inline std::int64_t realtime_ns() noexcept {
  return detail::clock_ns(CLOCK_REALTIME);
}

}  // namespace ildvs
