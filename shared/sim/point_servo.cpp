#include "sim/point_servo.hpp"

#include <cmath>

#include "core/camera.hpp"
#include "core/frames.hpp"

namespace ildvs::sim {

PointScene square_target(double side_m) {
  const double h = 0.5 * side_m;
  // Camera axes: x right, y down, z forward. Seen from a camera at (0, 0, −d) looking along +z, these project
  // to (u_min, v_min), (u_min, v_max), (u_max, v_max), (u_max, v_min).
  return {{Eigen::Vector3d(-h, -h, 0.0), Eigen::Vector3d(-h, h, 0.0), Eigen::Vector3d(h, h, 0.0),
           Eigen::Vector3d(h, -h, 0.0)}};
}

bool project_scene(const PointScene& scene, const CameraIntrinsics& camera, const Pose& world_T_cam,
                   CornerFeatures& out) {
  const Pose cam_T_world = inverse(world_T_cam);
  for (int i = 0; i < 4; ++i) {
    const auto px = project(camera, transform_point(cam_T_world, scene.points_world[i]), 1e-3);
    if (!px) return false;
    out.segment<2>(2 * i) = *px;
  }
  return true;
}

PointServoResult simulate_point_servo(const PointServoConfig& cfg, const SigmaFunction& sigma) {
  PointServoResult result;
  SchemeParams params = cfg.scheme;
  params.ee_T_cam = Pose::identity();

  SchemeInput in;
  if (!project_scene(cfg.scene, params.camera, cfg.goal_world_T_cam, in.desired)) {
    result.status = Status::bad_depth;
    return result;
  }
  const double dt = 1.0 / cfg.rate_hz;
  const auto steps = static_cast<long>(std::llround(cfg.duration_s * cfg.rate_hz));
  const auto record_every = std::max(1L, static_cast<long>(std::llround(cfg.record_every_s * cfg.rate_hz)));
  result.trace.reserve(static_cast<std::size_t>(steps / record_every + 2));

  Pose pose = cfg.start_world_T_cam;
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (!project_scene(cfg.scene, params.camera, pose, in.features)) {
      result.status = Status::bad_depth;
      break;
    }
    in.base_R_ee = pose.orientation;
    in.sigma_base = sigma ? sigma(t, pose) : Twist::Zero();
    const SchemeOutput out = compute_scheme(in, params);
    if (out.status != Status::ok) {
      result.status = out.status;
      break;
    }
    result.final_eta = out.law.eta;
    if (k % record_every == 0 || k == steps) {
      result.trace.push_back(
          {t, pose, out.law.eta, out.law.alpha, out.law.branch, out.velocity_camera, in.features});
    }
    if (k < steps) pose = integrate_base_twist(pose, out.velocity_base, dt);
  }
  return result;
}

}  // namespace ildvs::sim
