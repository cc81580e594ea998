#include "periodic_wakeup.hpp"

#include <cerrno>
#include <ctime>

namespace ildvs::controld {

PeriodicWakeup::PeriodicWakeup(std::int64_t period_ns, std::int64_t start_ns)
    : period_ns_(period_ns), next_ns_(start_ns) {}

Tick PeriodicWakeup::wait() noexcept {
  timespec deadline{};
  deadline.tv_sec = static_cast<time_t>(next_ns_ / 1'000'000'000);
  deadline.tv_nsec = static_cast<long>(next_ns_ % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr) == EINTR) {
  }
  return account(monotonic_ns());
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

}  // namespace ildvs::controld
