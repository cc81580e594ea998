// Point-feature interaction matrix in pixels (DESIGN §3.2) and the depth policies that feed it.
#pragma once

#include "core/camera.hpp"
#include "core/types.hpp"

namespace ildvs {

// How the depth Z of the corners is obtained. Boxes carry no depth; the paper used a constant.
struct DepthPolicy {
  enum class Kind : std::uint8_t {
    constant,     // Z = value (metres); il-dvs used 0.17 m
    object_size,  // Z ≈ f_x · S / side_px with S = value, the object's known size in metres
  };
  Kind kind = Kind::constant;
  double value = 0.17;
  double min_depth_m = 0.01;  // below this (or non-finite) the matrix is refused: 1/Z would explode

  static DepthPolicy constant(double z_m) { return {Kind::constant, z_m}; }
  static DepthPolicy from_object_size(double size_m) { return {Kind::object_size, size_m}; }
};

// The 2×6 interaction matrix of one point at normalised (x, y) and depth Z, in normalised units.
Eigen::Matrix<double, 2, 6> point_interaction_normalised(double x, double y, double z);

// The same in pixels: rows scaled by f_x and f_y, the point given in pixels.
Eigen::Matrix<double, 2, 6> point_interaction_pixels(const CameraIntrinsics& camera,
                                                     const Eigen::Vector2d& pixel, double z);

// Depth of the corners under `policy`; status bad_depth when it is below policy.min_depth_m or not finite.
struct DepthEstimate {
  double depth_m = 0.0;
  Status status = Status::ok;
};
DepthEstimate estimate_depth(const CornerFeatures& corners, const CameraIntrinsics& camera,
                             const DepthPolicy& policy);

// The stacked 8×6 matrix of the four corners, all at the policy's depth.
struct InteractionResult {
  InteractionMatrix L = InteractionMatrix::Zero();
  double depth_m = 0.0;
  Status status = Status::ok;
};
InteractionResult corner_interaction(const CornerFeatures& corners, const CameraIntrinsics& camera,
                                     const DepthPolicy& policy);

}  // namespace ildvs
