// PNG figures of the NODE tools (`ildvs train`, `ildvs rollout`): demonstrated and rolled-out end-effector
// paths in top and side views with the orientation angle over time, and the training loss curve.
#pragma once

#include <string>
#include <vector>

#include "core/types.hpp"

namespace ildvs::tools {

struct PoseTrack {
  std::string label;           // empty: not in the legend
  std::vector<double> time_s;  // one per pose
  std::vector<Pose> poses;     // base frame, metres
  std::size_t color = 0;       // palette index: a demonstration and its rollout share one
  bool dashed = false;         // rollouts dashed, demonstrations solid
};

// Top view (x–y), side view (x–z), the angle to `goal` and the distance to `goal_position` over time.
void save_pose_tracks_png(const std::string& path, const std::string& title,
                          const std::vector<PoseTrack>& tracks, const Eigen::Quaterniond& goal,
                          const Eigen::Vector3d& goal_position);

// The loss of every iteration (thin) and its running mean over `window` iterations, log scale.
void save_loss_png(const std::string& path, const std::string& title, const std::vector<float>& loss,
                   std::size_t window = 200);

}  // namespace ildvs::tools
