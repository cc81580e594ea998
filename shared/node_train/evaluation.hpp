// How well a model reproduces its demonstrations: open-loop rollouts from each demonstration's first sample
// on the training time grid, and the final pose error against the demonstration's last sample (the issue's
// acceptance figures).
#pragma once

#include <vector>

#include "node/model.hpp"
#include "node/node_integrator.hpp"
#include "node_train/preprocess.hpp"

namespace ildvs::node_train {

// `samples` belief states (the first is x0), one demonstration period apart (dt = 1/f_demo, i.e. one training
// step Δτ), integrated by NodeIntegrator with the given state map.
std::vector<node::NodeStep> rollout(const node::NodeModel& model, const node::StateMap& map,
                                    const node::StateVector& x0, int samples);

struct RolloutError {
  double position_cm = 0.0;  // ‖p_T − p̂_T‖
  double angle_deg = 0.0;    // full rotation angle between q_T and q̂_T
  double epsilon = 0.0;      // the paper's ε = ‖Log(q̂_T ⊗ q̄_T)‖, half-angle radians
};

RolloutError final_pose_error(const Pose& reached, const Pose& demonstrated);

// For every demonstration: roll out over its length from its first sample and compare the final poses.
std::vector<RolloutError> demo_rollout_errors(const node::NodeModel& model, const TrainingData& data);

}  // namespace ildvs::node_train
