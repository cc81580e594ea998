// The time source of the bus engines: CLOCK_MONOTONIC in ns by default; tests pass their own to drive
// timeouts.
#pragma once

#include <cstdint>
#include <ctime>

namespace ildvs::bus {

using ClockFn = std::int64_t (*)() noexcept;

inline std::int64_t monotonic_now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace ildvs::bus
