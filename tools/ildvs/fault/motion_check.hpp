// The commanded motion in a window of status samples against the safety gate's limits: the peak linear and
// angular velocity, and acceleration and jerk from the twist of status samples some cycles apart. Pure, over
// the samples; the fault suite judges every fault's window with it.
//
// Time is counted in control cycles, not read from the stamps: each sample carries the number of commands
// the controller has sent (one per cycle), and the twist of that same cycle. A stamp says when the sample was
// published, which a loaded machine delays by milliseconds (under a command storm, 10 ms means then looked
// 60 % steeper than the gate allows). So the acceleration is the exact mean over at least 8 cycles, which the
// gate's per-cycle bound also bounds, and is judged; the jerk, a difference of such means over windows of
// unequal length, is only approximate and reported, not judged. The gate's per-cycle bounds themselves are
// unit-tested on every cycle (tests/unit/safety_gate_test.cpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "runs/demo_operator.hpp"
#include "safety/safety_gate.hpp"

namespace ildvs::tools::fault {

struct MotionPeaks {
  double linear_velocity = 0.0, angular_velocity = 0.0;          // ‖v‖ [m/s], ‖ω‖ [rad/s]
  double linear_acceleration = 0.0, angular_acceleration = 0.0;  // of the 10 ms means
  double linear_jerk = 0.0;
  std::size_t samples = 0;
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
