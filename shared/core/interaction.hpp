// Point-feature interaction matrix in pixels (docs/design.md §3.2) and the depth policies that feed it.
#pragma once

#include "core/box_features.hpp"
#include "core/camera.hpp"
#include "core/types.hpp"
#include "names/enum_names.hpp"

namespace ildvs {

// How the depth Z of the corners is obtained. Boxes carry no depth; the paper used a constant.
struct DepthPolicy {
  enum class Kind : std::uint8_t {
    constant,     // Z = value (metres); il-dvs used 0.17 m
    object_size,  // Z ≈ f_x · S / side_px with S = value, the object's known size in metres
    // Z where the ray through the box centre meets the horizontal plane z = value of the robot base (the
    // object's mid-height above the table): needs the camera pose, so it is resolved per cycle
    // (resolve_depth) into a constant before the law sees it. A box clipped by the image border shrinks
    // and object_size then overestimates Z (about 2x at the cup task's goal); the plane does not care.
    table_plane,
  };
  Kind kind = Kind::constant;
  double value = 0.17;
  double min_depth_m = 0.01;  // below this (or non-finite) the matrix is refused: 1/Z would explode

  static DepthPolicy constant(double z_m) { return {Kind::constant, z_m}; }
  static DepthPolicy from_object_size(double size_m) { return {Kind::object_size, size_m}; }
  static DepthPolicy on_table_plane(double plane_z_m) { return {Kind::table_plane, plane_z_m}; }
};
inline constexpr names::EnumName<DepthPolicy::Kind> depth_kind_names[] = {
    {DepthPolicy::Kind::constant, "constant"},
    {DepthPolicy::Kind::object_size, "object_size"},
    {DepthPolicy::Kind::table_plane, "table_plane"}};
static_assert(names::enum_names_complete(depth_kind_names, DepthPolicy::Kind::table_plane));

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
// table_plane is refused (bad_depth): resolve it first.
DepthEstimate estimate_depth(const CornerFeatures& corners, const CameraIntrinsics& camera,
                             const DepthPolicy& policy);
struct ResolvedDepth {
  DepthPolicy policy;
  Status status = Status::ok;
};

// The depth (camera-frame z) of the point where the ray through `pixel` meets the plane z = plane_z_m of the
// base frame; bad_depth when the ray is parallel to the plane, meets it behind the camera or nearer than
// min_depth_m; non_finite_input for NaN in the pose or pixel.
DepthEstimate depth_on_plane(const Pose& base_T_cam, const CameraIntrinsics& camera,
                             const Eigen::Vector2d& pixel, double plane_z_m, double min_depth_m);

// A policy the law can use without the pose: table_plane becomes constant(Z) at the corners' centre as seen
// from base_T_cam; the other kinds are returned unchanged. Status as depth_on_plane.
ResolvedDepth resolve_depth(const DepthPolicy& policy, const CornerFeatures& corners,
                            const CameraIntrinsics& camera, const Pose& base_T_cam);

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
  // border while the object reaches beyond it. The squared corners follow through the squaring (side = the
  // longer side, same centre). For a box inside the image this differs from corner_points only by where each
  // rate is evaluated; for a box the border clips (the cup task's goal: right and bottom edges pinned) it has
  // the lower rank the features really have, so what the box cannot see is left to the secondary task instead
  // of being "corrected" by a model that believes the pinned corners move.
  squared_box,
};
inline constexpr names::EnumName<InteractionModel> interaction_model_names[] = {
    {InteractionModel::corner_points, "corner_points"}, {InteractionModel::squared_box, "squared_box"}};
static_assert(names::enum_names_complete(interaction_model_names, InteractionModel::squared_box));

// The squared_box model: `raw` the detector's box (pixels), an edge within `border_tolerance_px` of the image
// border it faces counts as clipped. Depth from the policy applied to the squared box.
InteractionResult squared_box_interaction(const Box& raw, const CameraIntrinsics& camera,
                                          const DepthPolicy& policy, double border_tolerance_px = 1.0);

}  // namespace ildvs
