#include "core/feature_transport.hpp"

#include <algorithm>

#include "core/box_features.hpp"
#include "core/frames.hpp"

namespace ildvs {

TransportResult transport_corners(const CornerFeatures& s, const Pose& now_T_then,
                                  const CameraIntrinsics& camera, const DepthPolicy& policy) {
  TransportResult out;
  if (!s.allFinite() || !now_T_then.position.allFinite() || !now_T_then.orientation.coeffs().allFinite()) {
    return failure<TransportResult>(Status::non_finite_input);
  }
  if (!is_valid(camera)) return failure<TransportResult>(Status::invalid_parameters);
  const DepthEstimate depth = estimate_depth(s, camera, policy);
  if (depth.status != Status::ok) return failure<TransportResult>(depth.status);
  CornerFeatures moved;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d n = pixel_to_normalised(camera, s.segment<2>(2 * i));
    const Eigen::Vector3d then = depth.depth_m * Eigen::Vector3d(n.x(), n.y(), 1.0);
    const auto px = project(camera, transform_point(now_T_then, then), policy.min_depth_m);
    if (!px) return failure<TransportResult>(Status::bad_depth);
    moved.segment<2>(2 * i) = *px;
  }
  // The moved quadrilateral back to an axis-aligned box (each edge the mean of its two corners: C1, C2 share
  // u_min, C3, C4 u_max, C1, C4 v_min, C2, C3 v_max), squared like the pipeline squares detector boxes.
  const Box box{0.5 * (moved(0) + moved(2)), 0.5 * (moved(1) + moved(7)), 0.5 * (moved(4) + moved(6)),
                0.5 * (moved(3) + moved(5))};
  if (!is_valid(box)) {
    // The motion folded the box over: it cannot be what the camera sees.
    return failure<TransportResult>(Status::bad_depth);
  }
  out.corners = corner_features(square(box));
  return out;
}

}  // namespace ildvs
