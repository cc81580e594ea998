// The description of the end-effector camera as every config file writes it (the controller's `camera:`
// section, the simulated scene's `camera:`): intrinsics and the hand-eye transform, the same keys, checks and
// error texts everywhere, so a camera block can be copied from one file into another unchanged.
//
//   fx: 600.0   fy: 600.0   cx: 320.0   cy: 240.0   width: 640   height: 480
//   ee_T_cam: {position_m: [x, y, z], quaternion_wxyz: [w, x, y, z]}   # the camera frame in the end-effector
//   frame
#pragma once

#include <yaml-cpp/yaml.h>

#include "config/yaml_config.hpp"
#include "core/camera.hpp"

namespace ildvs::config {

struct CameraSection {
  CameraIntrinsics intrinsics;
  Pose ee_T_cam;
};

// Reads the keys above from `camera` (other keys of that map are left to the caller). Throws ConfigError.
CameraSection read_camera_section(const Node& camera);

// Writes the same keys into an open YAML map (shortest faithful numbers).
void emit_camera_section(YAML::Emitter& out, const CameraSection& camera);

}  // namespace ildvs::config
