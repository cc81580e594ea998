#include "node/state_map.hpp"

#include "core/so3.hpp"

namespace ildvs::node {

StateVector StateMap::to_state(const NodeFeatures& f, const Pose& base_T_ee) const {
  StateVector x;
  x.segment<4>(kFeatureOffset) = f;
  x.segment<3>(kPositionOffset) = position_scale * base_T_ee.position;
  x.segment<3>(kOrientationOffset) = orientation_state(base_T_ee.orientation);
  return x;
}

Eigen::Vector3d StateMap::orientation_state(const Eigen::Quaterniond& q) const {
  return orientation_scale * quat_log(goal.conjugate() * q);
}

Pose StateMap::pose(const StateVector& x) const {
  const Eigen::Vector3d rho = x.segment<3>(kOrientationOffset) / orientation_scale;
  return {x.segment<3>(kPositionOffset) / position_scale, (goal * quat_exp(rho)).normalized()};
}

Twist StateMap::base_twist(const StateVector& x, const StateVector& x_rate) const {
  const Eigen::Vector3d rho = x.segment<3>(kOrientationOffset) / orientation_scale;
  const Eigen::Vector3d rho_rate = x_rate.segment<3>(kOrientationOffset) / orientation_scale;
  const Eigen::Vector3d omega_body = right_jacobian(2.0 * rho) * (2.0 * rho_rate);
  Twist v;
  v.head<3>() = x_rate.segment<3>(kPositionOffset) / position_scale;
  v.tail<3>() = pose(x).orientation * omega_body;
  return v;
}

}  // namespace ildvs::node
