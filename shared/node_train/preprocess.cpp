#include "node_train/preprocess.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "core/so3.hpp"

namespace ildvs::node_train {
namespace {

// r is continuous only while q_g⁻¹ ⊗ q stays away from a half turn, where Log switches hemisphere.
constexpr double kMaxAngleFromGoalDeg = 170.0;

}  // namespace

Box squared_box_px(const DemoSample& s, double w, double h) {
  const Eigen::Vector4d& b = s.bbox_normalised;
  return square(Box{b[0] * w, b[1] * h, b[2] * w, b[3] * h});
}

TrainingData preprocess(const DemoSet& set, const PreprocessOptions& o) {
  if (!(o.image_width > 0) || !(o.image_height > 0))
    throw std::invalid_argument("image size must be positive");
  if (!(o.rate_hz > 0)) throw std::invalid_argument("demonstration rate must be positive");
  if (set.demos.empty()) throw std::invalid_argument(set.source + ": no demonstrations");
  TrainingData data;
  data.source = set.source;
  data.options = o;

  std::vector<Eigen::Quaterniond> finals;
  for (const auto& d : set.demos)
    finals.push_back(d.samples.back().orientation);
  data.map.goal = mean_orientation(finals);
  Eigen::Vector4d box_sum = Eigen::Vector4d::Zero();

  for (std::size_t i = 0; i < set.demos.size(); ++i) {
    const Demonstration& d = set.demos[i];
    node::StateMap map = data.map;
    if (o.goal_mode == node::GoalMode::per_demo) map.goal = finals[i];
    StateTrajectory x(node::kStateSize, static_cast<Eigen::Index>(d.samples.size()));
    for (std::size_t k = 0; k < d.samples.size(); ++k) {
      const DemoSample& s = d.samples[k];
      if (angle_between_deg(s.orientation, map.goal) > kMaxAngleFromGoalDeg) {
        throw DemoFormatError(set.source + ":" + std::to_string(d.first_line + k) + ": demo " +
                              std::to_string(d.id) + " step " + std::to_string(k) + " is more than " +
                              std::to_string(static_cast<int>(kMaxAngleFromGoalDeg)) +
                              " degrees from the goal orientation");
      }
      const Box box = squared_box_px(s, o.image_width, o.image_height);
      x.col(static_cast<Eigen::Index>(k)) =
          map.to_state(node_features(box, o.image_width, o.image_height), Pose{s.position_m, s.orientation});
    }
    const Box last = squared_box_px(d.samples.back(), o.image_width, o.image_height);
    box_sum += Eigen::Vector4d(last.u_min, last.v_min, last.u_max, last.v_max);
    data.demos.push_back(std::move(x));
    data.demo_maps.push_back(map);
  }
  box_sum /= static_cast<double>(set.demos.size());
  data.desired_box_px = {box_sum[0], box_sum[1], box_sum[2], box_sum[3]};
  return data;
}

}  // namespace ildvs::node_train
