// The simulated world as a YAML file (config/sim/*.yaml): the simulated camera (intrinsics and its mounting
// on the end effector) and the scene it sees. Read strictly like every ildvs config (unknown keys, wrong
// types, out-of-range values are errors naming file, line and key).
//
//   camera: {fx, fy, cx, cy, width, height, ee_T_cam: {position_m, quaternion_wxyz}}   #
//   config/camera_section.hpp table:  {height_m, centre_m: [x, y], size_m: [x, y], checker_m, colour_a_bgr,
//   colour_b_bgr} object: {shape: box | cylinder, size_m: [x, y, z], position_m: [x, y], yaw_rad, colour_bgr}
//   light:  {towards_light: [x, y, z], ambient}
//   background_bgr: [b, g, r]
#pragma once

#include <string>

#include "config/yaml_config.hpp"
#include "sim/scene.hpp"

namespace ildvs::sim {

struct SimWorld {
  SimCamera camera;
  Scene scene;
};

// Throws config::ConfigError.
SimWorld read_sim_world(const config::Node& root);
SimWorld load_sim_world(const std::string& path);

// The file text: `header` (each line prefixed with "# "), then every key with its value.
std::string sim_world_yaml(const SimWorld& world, const std::string& header);

}  // namespace ildvs::sim
