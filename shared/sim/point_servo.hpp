// Closed-loop simulation of visual servoing on four 3-D points seen by an ideal camera that moves as
// commanded: the smallest closed loop around compute_scheme, with the camera itself as the end effector.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "core/schemes.hpp"

namespace ildvs::sim {

struct PointScene {
  std::array<Eigen::Vector3d, 4> points_world;  // projected in order as C1..C4
};

// A square of `side_m` in the world plane z = 0, centred at the origin: a camera at (0, 0, −d) with identity
// orientation (looking along +z) sees its corners as C1..C4 of an axis-aligned box.
PointScene square_target(double side_m);

// Pixels of the four points seen from world_T_cam; false when a point is behind the camera.
bool project_scene(const PointScene& scene, const CameraIntrinsics& camera, const Pose& world_T_cam,
                   CornerFeatures& out);

struct PointServoConfig {
  SchemeParams scheme;  // ee_T_cam is ignored: the camera is the end effector
  PointScene scene = square_target(0.10);
  Pose goal_world_T_cam;
  Pose start_world_T_cam;
  double rate_hz = 1000.0;
  double duration_s = 10.0;
  double record_every_s = 0.01;  // trace decimation
};

struct PointServoSample {
  double t = 0.0;
  Pose world_T_cam;
  double eta = 0.0;
  double alpha = 0.0;
  LawBranch branch = LawBranch::none;
  Twist velocity_camera = Twist::Zero();
  CornerFeatures features = CornerFeatures::Zero();
};

struct PointServoResult {
  std::vector<PointServoSample> trace;
  double final_eta = 0.0;
  Status status =
      Status::ok;  // first non-ok status of the law, or a point fell behind the camera (bad_depth)
};

// σ(t, world_T_cam) as an end-effector (= camera) base twist; empty for σ = 0.
using SigmaFunction = std::function<Twist(double, const Pose&)>;

PointServoResult simulate_point_servo(const PointServoConfig& config, const SigmaFunction& sigma = {});

}  // namespace ildvs::sim
