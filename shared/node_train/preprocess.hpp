// Demonstrations → NODE training states (docs/design.md §3.5, issue 3): boxes squared in pixel space
// (run-time boxes are squared) and scaled to NODE features, positions to centimetres, orientations to r =
// 100·Log(q_g⁻¹ ⊗ q).
#pragma once

#include <string>
#include <vector>

#include "core/box_features.hpp"
#include "node/model.hpp"
#include "node/state_map.hpp"
#include "node_train/demo_csv.hpp"

namespace ildvs::node_train {

struct PreprocessOptions {
  double image_width = 640.0;  // the shipped data's detector image, pixels
  double image_height = 480.0;
  double rate_hz = 40.0;  // demonstration sampling rate f_demo
  node::GoalMode goal_mode = node::GoalMode::task_mean;
};

using StateTrajectory = Eigen::Matrix<double, node::kStateSize, Eigen::Dynamic>;  // one column per sample

struct TrainingData {
  std::string source;
  PreprocessOptions options;
  node::StateMap map;  // the model's: q_g = mean of the demos' final orientations
  std::vector<node::StateMap>
      demo_maps;  // the map each demonstration was converted with (= map unless per-demo goals)
  std::vector<StateTrajectory> demos;
  Box desired_box_px;  // mean of the demos' final squared boxes

  int samples() const { return demos.empty() ? 0 : static_cast<int>(demos.front().cols()); }
  int demo_count() const { return static_cast<int>(demos.size()); }
};

// The detector box of a sample, in pixels and squared.
Box squared_box_px(const DemoSample& s, double image_width, double image_height);

// Throws std::invalid_argument for non-positive image size or rate, and DemoFormatError naming the demo and
// step where an orientation is so far (> 170°) from the goal that r would jump between hemispheres.
TrainingData preprocess(const DemoSet& demos, const PreprocessOptions& options);

}  // namespace ildvs::node_train
