// The simulated world from real demonstrations: where each task's object stands, its size and shape, the
// table's height and where the camera sits on the end effector (hand-eye), fitted so that the silhouette
// boxes seen from the demonstrated poses match the boxes the detector recorded. One robot carries one camera,
// so tasks fitted together share one hand-eye (and, if asked, one table). The demonstrations carry poses and
// boxes but no calibration, so the hand-eye is a fitted quantity; the intrinsics and whatever the boxes
// cannot see (a box's height seen from above, a cup's wall and floor and its handle's thickness) are fixed
// priors.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "sim/scene.hpp"

namespace ildvs::sim {

// One demonstrated view: the end-effector pose and the detector's (raw, unsquared) box in pixels.
struct ViewSample {
  Pose base_T_ee;
  Box box_px;
  int demo = 0;  // which demonstration it belongs to (for per-demo reports)
  int step = 0;  // its sample index in that demonstration (for per-phase reports)
};

// One task: its views and what is known of its object beforehand. The prior's shape is kept; which of its
// numbers are fitted depends on the shape:
//   box:      position, yaw, length and width (height fixed);
//   cylinder: position and diameter (height fixed);
//   cup:      position, rim and bottom diameter, height, and with a handle its direction (yaw), its extent
//             along the cup and its reach (rim width, floor and the handle's thickness fixed: a box cannot
//             see them).
struct FitTask {
  std::string name;
  std::vector<ViewSample> views;
  SceneObject prior;
};

enum class TableFit : std::uint8_t {
  fixed,     // the table at table_height_m for every task
  shared,    // one fitted height for all tasks (one table)
  per_task,  // one fitted height per task (to see whether the tasks agree)
};

struct SceneFitOptions {
  CameraIntrinsics camera;
  TableFit table = TableFit::fixed;
  double table_height_m = 0.0;  // the fixed height, or where fitted ones start
  int yaw_starts = 8;  // hand-eye rotations about the flange axis tried, and a cup handle's directions
  int max_iterations = 150;
  // Several tasks: weigh each task's residuals by 1/(its rms px), re-estimated twice (the maximum-likelihood
  // fit when tasks differ in noise); false: every box coordinate of every task counts the same.
  bool weigh_tasks = true;
};

struct TaskFit {
  SceneObject object;
  double table_height_m = 0.0;
  double rms_px = 0.0;  // over the task's box coordinates
  double max_px = 0.0;
  double weight = 1.0;  // its residuals' factor in the final solve (SceneFitOptions::weigh_tasks)
};

// A fitted number and its standard error: the residuals' spread propagated through the fit's Jacobian,
// σ·√((JᵀJ)⁻¹)ᵢᵢ with σ² = Σr²/(m − n). It says what the data pins down (millimetres) and what it barely sees
// (a large error), not the truth: the residuals are not independent noise.
struct FittedParameter {
  std::string name;  // e.g. "hand-eye x m", "cup bottom diameter m"
  double value = 0.0;
  double standard_error = 0.0;
};

struct SceneFitResult {
  Pose ee_T_cam;
  std::vector<TaskFit> tasks;  // in the order given
  double rms_px = 0.0;         // over all box coordinates of all tasks
  double max_px = 0.0;
  int iterations = 0;  // of the final joint solve
  std::vector<FittedParameter> parameters;
};

// Residual of one sample: the visible box (what a perfect detector reports) minus the recorded box (4
// numbers, px); a large penalty for every coordinate when the object is not (entirely) in front of the camera
// or not in the image.
Eigen::Vector4d box_residual(const Scene& scene, const CameraIntrinsics& camera, const Pose& ee_T_cam,
                             const ViewSample& sample);
Eigen::Vector4d box_residual(const ObjectSilhouette& object, const CameraIntrinsics& camera,
                             const Pose& ee_T_cam, const ViewSample& sample);

// Deterministic: the same input gives the same result. Throws std::invalid_argument for no tasks, a task
// without views, an invalid cup prior or invalid intrinsics.
SceneFitResult fit_scene(const std::vector<FitTask>& tasks, const SceneFitOptions& options);

// The point nearest (least squares) to the rays through the box centres: a closed-form first guess of the
// object's position, also used to start fit_scene.
Eigen::Vector3d nearest_point_to_box_rays(const std::vector<ViewSample>& samples,
                                          const CameraIntrinsics& camera, const Pose& ee_T_cam);

}  // namespace ildvs::sim
