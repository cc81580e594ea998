// Open-loop rollouts from many starts, as the run time integrates them (NodeIntegrator from the start's
// features and pose), each compared with its demonstration's final pose and checked against the model's
// envelope at every step (issue 11: `ildvs node-check`).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "node/envelope.hpp"
#include "node/model.hpp"
#include "node_train/demo_csv.hpp"
#include "node_train/evaluation.hpp"
#include "node_train/perturbed_starts.hpp"

namespace ildvs::node_train {

struct RobustnessOptions {
  double dt_s = 0.0;        // integration period; 0: one demonstration sample (the training step)
  double duration_s = 0.0;  // 0: the demonstrations' length (τ from 0 to 1)
  // A rollout "reaches the goal" when it ends within both of these of its demonstration's final pose.
  double max_position_cm = 5.0;
  double max_angle_deg = 10.0;
  // What the end is compared with: each start's own demonstration's final pose (unset, as `ildvs rollout`),
  // or one pose for all (e.g. the task goal: the mean final position and the model's q_g).
  std::optional<Pose> common_goal;
  int threads = 2;
};

// The task goal of a demonstration set: the mean of the final positions and the chordal mean of the final
// orientations (the model's q_g in the default goal mode).
Pose task_goal(const DemoSet& demos);

struct StartOutcome {
  int demo = 0;
  Pose end_pose;     // the final belief pose
  RolloutError end;  // final belief pose against the demonstration's final pose (or the common goal)
  bool reached = false;
  // Over the rollout, start included: the smallest envelope weight, whether the belief went past the bounds
  // (weight < 1) and whether it left the envelope (weight 0, beyond bounds + margin), and at the first such
  // step which block was out.
  double min_weight = 1.0;
  bool outside_bounds = false;
  bool left_envelope = false;
  double left_at_s = 0.0;
  node::StateBlock left_block = node::StateBlock::none;
  bool failed = false;  // a step reported a Status other than ok
};

// One outcome per start, in the order of `starts`; results do not depend on `threads`. progress(done) is
// called from the calling thread. Throws std::invalid_argument for bad options.
std::vector<StartOutcome> run_starts(const node::NodeModel& model, const DemoSet& demos,
                                     const std::vector<PerturbedStart>& starts,
                                     const RobustnessOptions& options,
                                     const std::function<void(std::size_t)>& progress = {});

struct RobustnessSummary {
  int starts = 0;
  int reached = 0;    // within max_position_cm and max_angle_deg
  int left = 0;       // left the envelope at some step
  int unflagged = 0;  // missed the goal without ever leaving the envelope
  int failed = 0;     // a step failed (non-finite)
  double median_cm = 0.0, p95_cm = 0.0, max_cm = 0.0;
  double median_deg = 0.0, p95_deg = 0.0, max_deg = 0.0;
  double reached_fraction() const { return starts ? static_cast<double>(reached) / starts : 0.0; }
};

// Over the outcomes whose demo is `demo` (−1: all).
RobustnessSummary summarise(const std::vector<StartOutcome>& outcomes, int demo = -1);

}  // namespace ildvs::node_train
