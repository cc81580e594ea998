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

DepthEstimate depth_on_plane(const Pose& base_T_cam, const CameraIntrinsics& c, const Eigen::Vector2d& pixel,
                             double plane_z_m, double min_depth_m) {
  if (!base_T_cam.position.allFinite() || !base_T_cam.orientation.coeffs().allFinite() ||
      !pixel.allFinite() || !std::isfinite(plane_z_m))
    return {0.0, Status::non_finite_input};
  // The ray p + t·R·(x, y, 1): t is the camera-frame z of the point it reaches.
  const Eigen::Vector2d xy = pixel_to_normalised(c, pixel);
  const Eigen::Vector3d d = base_T_cam.orientation * Eigen::Vector3d(xy.x(), xy.y(), 1.0);
  if (!(std::abs(d.z()) > 1e-9)) return {0.0, Status::bad_depth};
  const double t = (plane_z_m - base_T_cam.position.z()) / d.z();
  if (!std::isfinite(t) || !(t >= min_depth_m)) return {0.0, Status::bad_depth};
  return {t, Status::ok};
}

ResolvedDepth resolve_depth(const DepthPolicy& policy, const CornerFeatures& s, const CameraIntrinsics& c,
                            const Pose& base_T_cam) {
  if (policy.kind != DepthPolicy::Kind::table_plane) return {policy, Status::ok};
  const Eigen::Vector2d centre(0.5 * (s(0) + s(6)), 0.5 * (s(1) + s(3)));
  const DepthEstimate z = depth_on_plane(base_T_cam, c, centre, policy.value, policy.min_depth_m);
  DepthPolicy out = DepthPolicy::constant(z.depth_m);
  out.min_depth_m = policy.min_depth_m;
  return {out, z.status};
}

DepthEstimate estimate_depth(const CornerFeatures& s, const CameraIntrinsics& c, const DepthPolicy& policy) {
  if (policy.kind == DepthPolicy::Kind::table_plane) return {0.0, Status::bad_depth};  // unresolved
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
    return failure<InteractionResult>(Status::invalid_parameters);
  }
  if (!s.allFinite()) return failure<InteractionResult>(Status::non_finite_input);
  const DepthEstimate depth = estimate_depth(s, c, policy);
  if (depth.status != Status::ok) return failure<InteractionResult>(depth.status);
  for (int i = 0; i < 4; ++i) {
    out.L.block<2, 6>(2 * i, 0) = point_interaction_pixels(c, s.segment<2>(2 * i), depth.depth_m);
  }
  out.depth_m = depth.depth_m;
  return out;
}

InteractionResult squared_box_interaction(const Box& raw, const CameraIntrinsics& c,
                                          const DepthPolicy& policy, double tolerance) {
  InteractionResult out;
  if (!is_valid(c) || !std::isfinite(policy.min_depth_m) || !(policy.min_depth_m > 0.0) ||
      !std::isfinite(tolerance)) {
    return failure<InteractionResult>(Status::invalid_parameters);
  }
  if (!std::isfinite(raw.u_min) || !std::isfinite(raw.v_min) || !std::isfinite(raw.u_max) ||
      !std::isfinite(raw.v_max)) {
    return failure<InteractionResult>(Status::non_finite_input);
  }
  if (!is_valid(raw)) {
    return failure<InteractionResult>(Status::bad_depth);  // a degenerate box: no depth, no edges
  }
  const Box sq = square(raw);
  const DepthEstimate depth = estimate_depth(corner_features(sq), c, policy);
  if (depth.status != Status::ok) return failure<InteractionResult>(depth.status);
  const double z = depth.depth_m;
  const double um = 0.5 * (raw.u_min + raw.u_max), vm = 0.5 * (raw.v_min + raw.v_max);
  using Row = Eigen::Matrix<double, 1, 6>;
  // Each edge's rate: the u (or v) row of the point at the middle of that edge; zero where the border clips
  // it.
  const auto u_row = [&](double u, bool clipped) -> Row {
    return clipped ? Row::Zero() : Row(point_interaction_pixels(c, {u, vm}, z).row(0));
  };
  const auto v_row = [&](double v, bool clipped) -> Row {
    return clipped ? Row::Zero() : Row(point_interaction_pixels(c, {um, v}, z).row(1));
  };
  const Row du_min = u_row(raw.u_min, raw.u_min <= tolerance);
  const Row du_max = u_row(raw.u_max, raw.u_max >= c.width - tolerance);
  const Row dv_min = v_row(raw.v_min, raw.v_min <= tolerance);
  const Row dv_max = v_row(raw.v_max, raw.v_max >= c.height - tolerance);
  // Squaring: the longer side stays, the shorter one becomes its length about the same centre.
  Row su_min = du_min, su_max = du_max, sv_min = dv_min, sv_max = dv_max;
  if (raw.width() >= raw.height()) {
    const Row centre = 0.5 * (dv_min + dv_max), half_side = 0.5 * (du_max - du_min);
    sv_min = centre - half_side;
    sv_max = centre + half_side;
  } else {
    const Row centre = 0.5 * (du_min + du_max), half_side = 0.5 * (dv_max - dv_min);
    su_min = centre - half_side;
    su_max = centre + half_side;
  }
  out.L << su_min, sv_min,  // C1
      su_min, sv_max,       // C2
      su_max, sv_max,       // C3
      su_max, sv_min;       // C4
  out.depth_m = z;
  return out;
}

}  // namespace ildvs
