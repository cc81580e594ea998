#include "config/camera_section.hpp"

#include "config/yaml_print.hpp"

namespace ildvs::config {

CameraSection read_camera_section(const Node& cam) {
  CameraSection c;
  auto& k = c.intrinsics;
  k.fx = cam.number("fx", 1e-3, 1e6);
  k.fy = cam.number("fy", 1e-3, 1e6);
  k.cx = cam.number("cx", -1e6, 1e6);
  k.cy = cam.number("cy", -1e6, 1e6);
  k.width = cam.integer("width", 1, 100000);
  k.height = cam.integer("height", 1, 100000);
  c.ee_T_cam = cam.pose("ee_T_cam");
  return c;
}

void emit_camera_section(YAML::Emitter& out, const CameraSection& c) {
  const auto& k = c.intrinsics;
  out << YAML::Key << "fx" << YAML::Value << k.fx << YAML::Key << "fy" << YAML::Value << k.fy << YAML::Key
      << "cx" << YAML::Value << k.cx << YAML::Key << "cy" << YAML::Value << k.cy << YAML::Key << "width"
      << YAML::Value << k.width << YAML::Key << "height" << YAML::Value << k.height;
  emit_pose(out, "ee_T_cam", c.ee_T_cam);
}

}  // namespace ildvs::config
