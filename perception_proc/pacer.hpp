// Holds back delivery to `fps` (0: no pacing) on an absolute CLOCK_MONOTONIC schedule, so file and simulated
// sources stand in for a camera.
#pragma once

#include <chrono>
#include <cstdint>
#include <thread>

#include "dds/entity.hpp"

namespace ildvs::perception {

class Pacer {
 public:
  explicit Pacer(double fps) : period_ns_(fps > 0.0 ? static_cast<std::int64_t>(1e9 / fps) : 0) {}
  void wait() {
    if (period_ns_ == 0) return;
    const std::int64_t now = ildvs::clock::monotonic_ns();
    if (next_ns_ == 0 || now > next_ns_ + period_ns_) next_ns_ = now;  // first frame, or fell behind: restart
    std::this_thread::sleep_for(std::chrono::nanoseconds(next_ns_ - now));
    next_ns_ += period_ns_;
  }

 private:
  std::int64_t period_ns_;
  std::int64_t next_ns_ = 0;
};

}  // namespace ildvs::perception
