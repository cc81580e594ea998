// Camera poses for the simulated-scene tests: a camera looking at a point from a given position, turned about
// its optical axis by a roll angle.
#pragma once

#include "core/types.hpp"

namespace ildvs::test {

// base_T_cam with the optical axis (camera z) from `eye` towards `target`; roll turns the image about it.
inline Pose look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double roll_rad) {
  const Eigen::Vector3d z = (target - eye).normalized();
  const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x0 = helper.cross(z).normalized();
  const Eigen::Vector3d y0 = z.cross(x0);
  Eigen::Matrix3d r;
  r << x0, y0, z;
  const Eigen::Quaterniond q = Eigen::Quaterniond(r) * Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ());
  return {eye, q.normalized()};
}

}  // namespace ildvs::test
