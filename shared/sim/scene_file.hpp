// The simulated world as a YAML file (config/sim/*.yaml): the simulated camera (intrinsics and its mounting
// on the end effector) and the scene it sees. Read strictly like every ildvs config (unknown keys, wrong
// types, out-of-range values are errors naming file, line and key). Keys (SI units, base frame, z up):
//
//   camera:  fx, fy, cx, cy, width, height, ee_T_cam: {position_m, quaternion_wxyz}
//   (config/camera_section.hpp) table:   height_m (the plane's z), centre_m: [x, y], size_m: [x, y],
//   checker_m (square side, 0: plain),
//            colour_a_bgr, colour_b_bgr (optional)
//   object:  shape: box | cylinder | cup
//            size_m: [x, y, z]   box: extents; cylinder: diameter, diameter, height; cup: outer diameter at
//                                the rim, the same, height
//            position_m: [x, y]  footprint centre on the table (a cup's axis)
//            yaw_rad             turn about z (a box's length, a cup's handle direction; optional, 0)
//            colour_bgr          optional
//            cup:                shape cup only, required
//              bottom_diameter_m   outer, at the table
//              rim_width_m         wall thickness (the opening's radius is size_m[0]/2 − rim_width_m)
//              floor_m             the inside's floor above the table
//              handle:             optional (none: no handle): {bottom_m, top_m (extent above the table),
//                                  reach_m (beyond the body's widest radius there), thickness_m}
//            opening:            shape cup only, optional on reading, always written: {centre_m: [x, y, z],
//                                radius_m}, derived (the rim's centre and inner radius) and checked against
//                                the keys above, so a reader of the file needs no geometry of its own
//   light:   towards_light: [x, y, z], ambient (optional)
//   background_bgr: [b, g, r] (optional)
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
