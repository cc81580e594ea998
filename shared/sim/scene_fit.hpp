// The simulated world from real demonstrations: where the object stands, how large it is and where the camera
// sits on the end effector (hand-eye), fitted so that the silhouette boxes seen from the demonstrated poses
// match the boxes the detector recorded. The demonstrations carry poses and boxes but no calibration, so the
// hand-eye is a fitted quantity; the intrinsics, the table height and the object's height are fixed priors
// (the height is barely observable from boxes seen from above).
#pragma once

#include <vector>

#include "sim/scene.hpp"

namespace ildvs::sim {

// One demonstrated view: the end-effector pose and the detector's (raw, unsquared) box in pixels.
struct ViewSample {
  Pose base_T_ee;
  Box box_px;
  int demo = 0;  // which demonstration it belongs to (for per-demo reports)
};

struct SceneFitOptions {
  CameraIntrinsics camera;
  ObjectShape shape = ObjectShape::box;
  double object_height_m = 0.04;
  double table_height_m = 0.0;
  int yaw_starts = 8;  // hand-eye rotations about the end-effector z tried as starts, evenly spaced
  int max_iterations = 150;
};

struct SceneFitResult {
  SceneObject object;  // position, yaw and size fitted; shape and height from the options
  Pose ee_T_cam;
  double rms_px = 0.0;  // over all box coordinates of all samples
  double max_px = 0.0;
  int iterations = 0;  // of the best start
};

// Residual of one sample: the visible box (what a perfect detector reports) minus the recorded box (4
// numbers, px); a large penalty for every coordinate when the object is not (entirely) in front of the camera
// or not in the image.
Eigen::Vector4d box_residual(const Scene& scene, const CameraIntrinsics& camera, const Pose& ee_T_cam,
                             const ViewSample& sample);

// Throws std::invalid_argument for an empty sample set or invalid intrinsics.
SceneFitResult fit_scene(const std::vector<ViewSample>& samples, const SceneFitOptions& options);

// The point nearest (least squares) to the rays through the box centres: a closed-form first guess of the
// object's position, also used to start fit_scene.
Eigen::Vector3d nearest_point_to_box_rays(const std::vector<ViewSample>& samples,
                                          const CameraIntrinsics& camera, const Pose& ee_T_cam);

}  // namespace ildvs::sim
