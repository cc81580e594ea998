// The motion in a window of status samples against the safety gate's limits: what was commanded and what the
// robot did. Pure, over the samples; the fault suite judges every fault's window with it.
//
// Commanded: each status carries the gate's twist and acceleration of its cycle and the number of commands
// sent (one per cycle). Velocity and acceleration are judged sample by sample, exactly. The jerk is judged as
// the change of the commanded acceleration between two samples over the cycles between them: the gate bounds
// every cycle's change by J·dt, so the mean over n cycles is bounded by J too, exactly, whatever the status
// rate. Time is counted in cycles, never read from the stamps (a stamp says when a sample was published,
// which a loaded machine delays by milliseconds).
//
// Measured: the robot's pose from its feedback, on the feedback's own time base (the cycle count minus the
// feedback's age). Its speed is the mean over windows of at least kMeasuredWindowCycles, its acceleration the
// change between consecutive windows; they are judged against the limits with a margin (kMeasuredMargin):
// a first-order-lag robot following a limited command never exceeds the command's limits, but the feedback's
// reception stamps carry the host's scheduling jitter. The measured jerk, a third difference of positions,
// is not judged.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "runs/demo_operator.hpp"
#include "safety/safety_gate.hpp"

namespace ildvs::tools::fault {

inline constexpr std::uint64_t kMeasuredWindowCycles = 20;
inline constexpr double kMeasuredVelocityMargin = 0.1;       // measured v ≤ (1 + this) · V
inline constexpr double kMeasuredAccelerationMargin = 0.25;  // measured a ≤ (1 + this) · A

struct MotionPeaks {
  // Commanded (the gate's output).
  double linear_velocity = 0.0, angular_velocity = 0.0;          // ‖v‖ [m/s], ‖ω‖ [rad/s]
  double linear_acceleration = 0.0, angular_acceleration = 0.0;  // ‖a‖ [m/s²], ‖α‖ [rad/s²]
  double linear_jerk = 0.0, angular_jerk = 0.0;                  // [m/s³], [rad/s³]
  // Measured (the robot's feedback).
  double measured_linear_velocity = 0.0, measured_angular_velocity = 0.0;
  double measured_linear_acceleration = 0.0, measured_angular_acceleration = 0.0;
  std::size_t samples = 0;
  std::size_t measured_windows = 0;  // windows the measured speed was taken over
};

struct MotionVerdict {
  MotionPeaks peaks;
  bool within = true;
  std::string exceeded;  // which limit, by how much; empty when within
};

// period_s: the control period (1 / loop.rate_hz).
MotionPeaks motion_peaks(const std::vector<ReceivedStatus>& history, std::size_t from, double period_s);
MotionVerdict judge_motion(const MotionPeaks& peaks, const safety::GateLimits& limits);

}  // namespace ildvs::tools::fault
