// The weight that lets the NODE's imitation through (SigmaSample::weight), as a pure rate-limited ramp: it
// moves towards its target by at most dt / fade_s per step and is shaped by smoothstep, so σ = weight ·
// σ_NODE starts and ends every fade with zero slope and never steps, whatever the target does. Targets: 1
// while the belief is inside the demonstrations' envelope and τ ≤ 1, 0 after the imitation ends, the
// envelope's own smooth weight in between.
#pragma once

#include <algorithm>

namespace ildvs::control {

class SigmaWeight {
 public:
  explicit SigmaWeight(double fade_s) : fade_s_(fade_s > 0.0 ? fade_s : 1e-9) {}

  void reset() noexcept { ramp_ = 1.0; }
  // One period of dt seconds towards `target` ∈ [0, 1]; returns the weight.
  double step(double target, double dt) noexcept {
    const double max_change = dt / fade_s_;
    ramp_ += std::clamp(std::clamp(target, 0.0, 1.0) - ramp_, -max_change, max_change);
    return value();
  }
  double value() const noexcept { return ramp_ * ramp_ * (3.0 - 2.0 * ramp_); }
  double fade_s() const noexcept { return fade_s_; }

 private:
  double fade_s_;
  double ramp_ = 1.0;
};

}  // namespace ildvs::control
