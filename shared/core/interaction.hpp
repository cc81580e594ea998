// Point-feature interaction matrix in pixels (docs/design.md §3.2) and the depth policies that feed it.
#pragma once

#include "core/box_features.hpp"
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

// How the corners' motion is modelled (docs/design.md §3.2).
enum class InteractionModel : std::uint8_t {
  // The four corners of the squared box as points on the object (the paper's model).
  corner_points,
  // The squared box as what it is: the square of the detector's box, whose four edges move like the object's
  // extreme points at the middle of each edge, except an edge the image border clips, which stays at the
  // border
  // while the object reaches beyond it. The squared corners follow through the squaring (side = the longer
  // side, same centre). For a box inside the image this differs from corner_points only by where each rate is
  // evaluated; for a box the border clips (the cup task's goal: right and bottom edges pinned) it has the
  // lower
  // rank the features really have, so what the box cannot see is left to the secondary task instead of being
  // "corrected" by a model that believes the pinned corners move.
  squared_box,
};

// The squared_box model: `raw` the detector's box (pixels), an edge within `border_tolerance_px` of the image
// border it faces counts as clipped. Depth from the policy applied to the squared box.
InteractionResult squared_box_interaction(const Box& raw, const CameraIntrinsics& camera,
                                          const DepthPolicy& policy, double border_tolerance_px = 1.0);

}  // namespace ildvs
