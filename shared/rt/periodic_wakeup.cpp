#include "rt/periodic_wakeup.hpp"

#include <cerrno>

namespace ildvs::rt {

Woke sleep_until_or_signal(std::int64_t deadline_ns) noexcept {
  const timespec deadline = to_timespec(deadline_ns);
  return clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR ? Woke::by_signal
                                                                                      : Woke::at_deadline;
}

void sleep_until(std::int64_t deadline_ns) noexcept {
  while (sleep_until_or_signal(deadline_ns) == Woke::by_signal) {
  }
}

PeriodicWakeup::PeriodicWakeup(std::int64_t period_ns, std::int64_t start_ns)
    : period_ns_(period_ns), next_ns_(start_ns) {}

Tick PeriodicWakeup::wait() noexcept {
  sleep_until(next_ns_);
  return account(clock::monotonic_ns());
}

Tick PeriodicWakeup::account(std::int64_t now_ns) noexcept {
  Tick t;
  t.scheduled_ns = next_ns_;
  t.now_ns = now_ns;
  t.late_ns = now_ns - next_ns_;
  t.overrun = t.late_ns > period_ns_;
  if (t.overrun) {
    ++overruns_;
    ++streak_;
    // Skip the deadlines already missed: the next cycle is the first deadline after now.
    const std::int64_t missed = t.late_ns / period_ns_;
    skipped_ += static_cast<std::uint64_t>(missed);
    next_ns_ += (missed + 1) * period_ns_;
  } else {
    streak_ = 0;
    next_ns_ += period_ns_;
  }
  return t;
}

}  // namespace ildvs::rt
