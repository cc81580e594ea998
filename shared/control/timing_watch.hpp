// The RT loop's timing watchdog (docs/design.md §5.3), pure: each cycle's lateness in, a verdict out. Two
// ways a late loop faults, whatever the robot's feedback does:
//   - one cycle that starts later than `max_late_ns` after its deadline (a single long stall: the robot got
//     no setpoint for that long, however smoothly it streams its own feedback);
//   - `overrun_count` overruns (cycles more than one period late) within `window_ns` (a loop that keeps
//     missing, however the host spaces the misses: the old "consecutive" streak could be dodged by a hog that
//     left one cycle in time between late ones).
// RT-safe: fixed storage, no allocation, no exceptions.
#pragma once

#include <array>
#include <cstdint>

namespace ildvs::control {

struct TimingLimits {
  std::int64_t max_late_ns = 3'000'000;    // a cycle starting later than this: fault
  std::uint32_t overrun_count = 20;        // this many overruns ...
  std::int64_t window_ns = 1'000'000'000;  // ... within this long: fault
};

enum class TimingVerdict : std::uint8_t { ok, late_cycle, overrun_rate };

class TimingWatch {
 public:
  // Upper bound of TimingLimits::overrun_count: the ring holds that many overrun stamps.
  static constexpr std::uint32_t max_overrun_count = 1024;

  explicit TimingWatch(const TimingLimits& limits) noexcept : limits_(limits) {}

  // One cycle that started at `now_ns`, `late_ns` after its deadline; `overrun`: more than one period late.
  TimingVerdict record(std::int64_t now_ns, std::int64_t late_ns, bool overrun) noexcept {
    if (overrun) {
      head_ = (head_ + 1) % stamps_.size();
      stamps_[head_] = now_ns;
      if (held_ < stamps_.size()) ++held_;
    }
    if (late_ns > limits_.max_late_ns) return TimingVerdict::late_cycle;
    if (overrun && held_ >= limits_.overrun_count &&
        now_ns - oldest_of_last(limits_.overrun_count) <= limits_.window_ns)
      return TimingVerdict::overrun_rate;
    return TimingVerdict::ok;
  }

  // Overruns within the window ending at `now_ns` (for status and the fault's detail).
  std::uint32_t overruns_in_window(std::int64_t now_ns) const noexcept {
    std::uint32_t n = 0;
    while (n < held_ && now_ns - stamps_[index(n)] <= limits_.window_ns)
      ++n;
    return n;
  }

  void clear() noexcept { held_ = 0; }
  const TimingLimits& limits() const noexcept { return limits_; }

 private:
  // Storage index of the overrun `age` records before the newest.
  std::size_t index(std::size_t age) const noexcept {
    return (head_ + stamps_.size() - age) % stamps_.size();
  }
  std::int64_t oldest_of_last(std::uint32_t n) const noexcept { return stamps_[index(n - 1)]; }

  TimingLimits limits_;
  std::array<std::int64_t, max_overrun_count> stamps_{};
  std::size_t head_ = 0;
  std::size_t held_ = 0;
};

}  // namespace ildvs::control
