#include "node_train/evaluation.hpp"

#include <stdexcept>

#include "core/so3.hpp"

namespace ildvs::node_train {

std::vector<node::NodeStep> rollout(const node::NodeModel& model, const node::StateMap& map,
                                    const node::StateVector& x0, int samples) {
  node::NodeIntegrator node(model, map);
  if (node.reset_state(x0) != Status::ok) throw std::invalid_argument("rollout start is not finite");
  std::vector<node::NodeStep> out;
  out.reserve(static_cast<std::size_t>(std::max(samples, 1)));
  node::NodeStep first;
  first.belief_base_T_ee = map.pose(x0);
  first.belief_features = map.features(x0);
  out.push_back(first);
  for (int k = 1; k < samples; ++k)
    out.push_back(node.step(1.0 / model.demo_rate_hz));
  return out;
}

RolloutError final_pose_error(const Pose& reached, const Pose& demonstrated) {
  return {100.0 * (reached.position - demonstrated.position).norm(),
          angle_between_deg(reached.orientation, demonstrated.orientation),
          orientation_error(reached.orientation, demonstrated.orientation)};
}

std::vector<RolloutError> demo_rollout_errors(const node::NodeModel& model, const TrainingData& data) {
  std::vector<RolloutError> errors;
  for (int i = 0; i < data.demo_count(); ++i) {
    const node::StateMap& map = data.demo_maps[static_cast<std::size_t>(i)];
    const StateTrajectory& demo = data.demos[static_cast<std::size_t>(i)];
    const auto traj = rollout(model, map, demo.col(0), static_cast<int>(demo.cols()));
    errors.push_back(final_pose_error(traj.back().belief_base_T_ee, map.pose(demo.col(demo.cols() - 1))));
  }
  return errors;
}

}  // namespace ildvs::node_train
