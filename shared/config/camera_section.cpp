#include "config/camera_section.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace ildvs::config {
namespace {

int integer(const Node& n, std::string_view key, int lo, int hi) {
  const int v = n.get<int>(key);
  if (v < lo || v > hi) {
    n.fail(key,
           std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

}  // namespace

CameraSection read_camera_section(const Node& cam) {
  CameraSection c;
  auto& k = c.intrinsics;
  k.fx = cam.number("fx", 1e-3, 1e6);
  k.fy = cam.number("fy", 1e-3, 1e6);
  k.cx = cam.number("cx", -1e6, 1e6);
  k.cy = cam.number("cy", -1e6, 1e6);
  k.width = integer(cam, "width", 1, 100000);
  k.height = integer(cam, "height", 1, 100000);
  const Node hand_eye = cam.child("ee_T_cam");
  const auto p = hand_eye.numbers("position_m", 3);
  c.ee_T_cam.position = Eigen::Vector3d(p[0], p[1], p[2]);
  const auto q = hand_eye.numbers("quaternion_wxyz", 4);
  const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
  if (std::abs(quat.norm() - 1.0) > 1e-6) hand_eye.fail("quaternion_wxyz", "must have unit norm");
  c.ee_T_cam.orientation = quat.normalized();
  return c;
}

void emit_camera_section(YAML::Emitter& out, const CameraSection& c) {
  const auto& k = c.intrinsics;
  out << YAML::Key << "fx" << YAML::Value << k.fx << YAML::Key << "fy" << YAML::Value << k.fy << YAML::Key
      << "cx" << YAML::Value << k.cx << YAML::Key << "cy" << YAML::Value << k.cy << YAML::Key << "width"
      << YAML::Value << k.width << YAML::Key << "height" << YAML::Value << k.height;
  const auto& p = c.ee_T_cam.position;
  const auto& q = c.ee_T_cam.orientation;
  out << YAML::Key << "ee_T_cam" << YAML::Value << YAML::BeginMap << YAML::Key << "position_m" << YAML::Value
      << YAML::Flow << std::vector<double>{p.x(), p.y(), p.z()} << YAML::Key << "quaternion_wxyz"
      << YAML::Value << YAML::Flow << std::vector<double>{q.w(), q.x(), q.y(), q.z()} << YAML::EndMap;
}

}  // namespace ildvs::config
