// How fast the robot really moves, from its measured poses (docs/design.md §5.3): a safely-limited-speed
// monitor on what the robot does, not on what the gate asked for. A robot that overshoots, a drive that runs
// away, a bus that delivers the wrong joint: the commanded twist is within the limits in every such case,
// only the measured motion shows it. Pure and allocation-free over the controller's pose history.
#pragma once

#include <cstdint>
#include <optional>

#include "control/pose_history.hpp"
#include "core/so3.hpp"

namespace ildvs::control {

struct MeasuredSpeed {
  double linear_m_s = 0.0;     // ‖Δp‖ / window
  double angular_rad_s = 0.0;  // ‖Log(R_now R_thenᵀ)‖ / window
};

// The mean speed over the `window_ns` before `now_stamp_ns`, where the robot measured `now`; nullopt while
// the history does not reach back that far. A mean over a window, not a difference of two feedbacks: the
// feedback's reception stamps jitter by the host's scheduling, which over one period would read as speed.
inline std::optional<MeasuredSpeed> measured_speed(const PoseHistory& history, std::int64_t now_stamp_ns,
                                                   const Pose& now, std::int64_t window_ns) noexcept {
  if (window_ns <= 0) return std::nullopt;
  const auto then = history.at(now_stamp_ns - window_ns, 0);
  if (!then) return std::nullopt;
  const double dt = static_cast<double>(window_ns) * 1e-9;
  MeasuredSpeed s;
  s.linear_m_s = (now.position - then->position).norm() / dt;
  s.angular_rad_s =
      rotation_vector(align_hemisphere(now.orientation, then->orientation) * then->orientation.conjugate())
          .norm() /
      dt;
  return s;
}

}  // namespace ildvs::control
