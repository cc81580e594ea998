// Absolute-time sleeps on CLOCK_MONOTONIC (clock_nanosleep with TIMER_ABSTIME): a loop that sleeps to its
// next deadline does not drift by the time its body took. PeriodicWakeup adds overrun accounting: a cycle
// that starts more than one period late is an overrun, the missed deadlines are skipped (the loop does not
// try to catch up with a burst of cycles) and consecutive overruns make a streak.
#pragma once

#include <cstdint>
#include <ctime>

#include "clock/clock.hpp"

namespace ildvs::rt {

// Nanoseconds on a clock as the timespec clock_nanosleep takes (ns ≥ 0).
constexpr timespec to_timespec(std::int64_t ns) noexcept {
  return {static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

enum class Woke : std::uint8_t { at_deadline, by_signal };
// One sleep until `deadline_ns` (monotonic_ns() time); a signal handler may end it early (by_signal), for a
// loop that checks a stop flag before sleeping again. RT-safe: one system call.
Woke sleep_until_or_signal(std::int64_t deadline_ns) noexcept;
// Sleeps until `deadline_ns`, again after every signal.
void sleep_until(std::int64_t deadline_ns) noexcept;

struct Tick {
  std::int64_t scheduled_ns = 0;  // the deadline this cycle was meant to start at
  std::int64_t now_ns = 0;        // when it really started
  std::int64_t late_ns = 0;       // now − scheduled: the wake-up latency (what cyclictest measures)
  bool overrun = false;           // late by more than one period
};

class PeriodicWakeup {
 public:
  PeriodicWakeup(std::int64_t period_ns, std::int64_t start_ns);

  // Sleeps until the next deadline and returns the tick. RT-safe: one system call, no allocation.
  Tick wait() noexcept;
  // The same bookkeeping for a given wake-up time (no sleep): the logic wait() uses, for tests.
  Tick account(std::int64_t now_ns) noexcept;

  std::int64_t period_ns() const { return period_ns_; }
  std::int64_t next_deadline_ns() const { return next_ns_; }
  std::uint64_t overruns() const { return overruns_; }
  std::uint64_t skipped_periods() const { return skipped_; }
  std::uint32_t streak() const { return streak_; }

 private:
  std::int64_t period_ns_;
  std::int64_t next_ns_;
  std::uint64_t overruns_ = 0;
  std::uint64_t skipped_ = 0;
  std::uint32_t streak_ = 0;
};

}  // namespace ildvs::rt
