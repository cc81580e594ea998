#include "node_train/demo_envelope.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ildvs::node_train {

node::StateEnvelope demo_envelope(const TrainingData& data, const EnvelopeMargins& m) {
  for (const double v : {m.features, m.position_cm, m.orientation_deg}) {
    if (!std::isfinite(v) || !(v > 0.0)) throw std::invalid_argument("envelope margins must be positive");
  }
  if (data.demos.empty() || data.samples() < 1) throw std::invalid_argument("no samples for the envelope");
  node::StateEnvelope e;
  e.lower.setConstant(std::numeric_limits<double>::infinity());
  e.upper.setConstant(-std::numeric_limits<double>::infinity());
  for (std::size_t d = 0; d < data.demos.size(); ++d) {
    const StateTrajectory& demo = data.demos[d];
    const node::StateMap& own = data.demo_maps[d];
    for (Eigen::Index k = 0; k < demo.cols(); ++k) {
      // Per-demo goals: the run time sees r relative to the model's goal, so the envelope is in that map.
      node::StateVector x = demo.col(k);
      if (own.goal.coeffs() != data.map.goal.coeffs())
        x.segment<3>(node::kOrientationOffset) = data.map.orientation_state(own.pose(x).orientation);
      e.lower = e.lower.cwiseMin(x);
      e.upper = e.upper.cwiseMax(x);
    }
  }
  const double half_angle_rad = 0.5 * m.orientation_deg * std::numbers::pi / 180.0;
  e.margin.segment<4>(node::kFeatureOffset).setConstant(m.features);
  e.margin.segment<3>(node::kPositionOffset).setConstant(data.map.position_scale * m.position_cm / 100.0);
  e.margin.segment<3>(node::kOrientationOffset).setConstant(data.map.orientation_scale * half_angle_rad);
  return e;
}

}  // namespace ildvs::node_train
