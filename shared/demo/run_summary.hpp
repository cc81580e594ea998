// What a closed-loop demo run achieved, from the controller's status samples: when it converged, the final
// image error, how far the end effector ended from the demonstrated final pose, and every hold and fault on
// the way. Pure: the demo shell converts rt/ildvs/status samples into StatusPoint and prints the result.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/state.hpp"
#include "core/types.hpp"

namespace ildvs::demo {

// One status sample, reduced to what the summary and the plots use.
struct StatusPoint {
  double t_s = 0.0;  // seconds since servoing was started (negative before)
  control::State state = control::State::idle;
  double eta_px = 0.0;
  double alpha = 0.0;
  Pose measured;  // base_T_ee
  std::uint32_t fault_bits = 0;
  std::string state_reason;  // the controller's text for its last transition
};

struct RunEvent {
  double t_s = 0.0;
  control::State state = control::State::idle;  // entered
  std::string reason;
};

struct RunSummary {
  bool converged = false;
  std::optional<double> converge_time_s;  // first entry into `converged`, since start
  double duration_s = 0.0;                // from start to the last sample
  double final_eta_px = 0.0;
  double final_position_error_m = 0.0;  // last measured position to the goal pose's
  double final_angle_deg = 0.0;         // full rotation angle to the goal orientation
  double final_epsilon_rad = 0.0;       // the paper's ε = ‖Log(q ⊗ q̄_goal)‖
  int holds = 0;
  int faults = 0;
  std::vector<RunEvent> events;  // every state change after the first sample
};

// Throws std::invalid_argument when there are no samples at or after t = 0.
RunSummary summarise_run(const std::vector<StatusPoint>& points, const Pose& goal);

// The summary as an aligned text table (one metric per line), then the events.
std::string format_summary(const RunSummary& summary);

}  // namespace ildvs::demo
