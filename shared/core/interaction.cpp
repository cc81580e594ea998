#include "core/interaction.hpp"

#include <cmath>

namespace ildvs {

Eigen::Matrix<double, 2, 6> point_interaction_normalised(double x, double y, double z) {
  const double iz = 1.0 / z;
  Eigen::Matrix<double, 2, 6> l;
  l << -iz, 0.0, x * iz, x * y, -(1.0 + x * x), y,  //
      0.0, -iz, y * iz, 1.0 + y * y, -x * y, -x;
  return l;
}

Eigen::Matrix<double, 2, 6> point_interaction_pixels(const CameraIntrinsics& c, const Eigen::Vector2d& px,
                                                     double z) {
  const Eigen::Vector2d xy = pixel_to_normalised(c, px);
  Eigen::Matrix<double, 2, 6> l = point_interaction_normalised(xy.x(), xy.y(), z);
  l.row(0) *= c.fx;
  l.row(1) *= c.fy;
  return l;
}

DepthEstimate estimate_depth(const CornerFeatures& s, const CameraIntrinsics& c, const DepthPolicy& policy) {
  double z = policy.value;
  if (policy.kind == DepthPolicy::Kind::object_size) {
    // Mean side of the (squared) box: C1→C4 is the width, C1→C2 the height.
    const double side_px = 0.5 * (std::abs(s(6) - s(0)) + std::abs(s(3) - s(1)));
    z = side_px > 0.0 ? c.fx * policy.value / side_px : 0.0;
  }
  if (!std::isfinite(z) || !(z >= policy.min_depth_m)) return {0.0, Status::bad_depth};
  return {z, Status::ok};
}

InteractionResult corner_interaction(const CornerFeatures& s, const CameraIntrinsics& c,
                                     const DepthPolicy& policy) {
  InteractionResult out;
  if (!is_valid(c) || !std::isfinite(policy.min_depth_m) || !(policy.min_depth_m > 0.0)) {
    out.status = Status::invalid_parameters;
    return out;
  }
  if (!s.allFinite()) {
    out.status = Status::non_finite_input;
    return out;
  }
  const DepthEstimate depth = estimate_depth(s, c, policy);
  if (depth.status != Status::ok) {
    out.status = depth.status;
    return out;
  }
  for (int i = 0; i < 4; ++i) {
    out.L.block<2, 6>(2 * i, 0) = point_interaction_pixels(c, s.segment<2>(2 * i), depth.depth_m);
  }
  out.depth_m = depth.depth_m;
  return out;
}

}  // namespace ildvs
