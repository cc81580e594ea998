#include "sim/scene_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "config/camera_section.hpp"

namespace ildvs::sim {
namespace {

using config::Node;

Bgr colour(const Node& n, std::string_view key, const Bgr& fallback) {
  if (!n.has(key)) return fallback;
  const auto v = n.numbers(key, 3);
  for (const double c : v) {
    if (!(c >= 0.0 && c <= 255.0) || c != std::floor(c)) n.fail(key, "colour values must be integers 0..255");
  }
  return {static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1]), static_cast<std::uint8_t>(v[2])};
}

Eigen::Vector2d vector2(const Node& n, std::string_view key) {
  const auto v = n.numbers(key, 2);
  return {v[0], v[1]};
}

std::vector<double> list(const Bgr& c) {
  return {double(c.b), double(c.g), double(c.r)};
}

}  // namespace

SimWorld read_sim_world(const Node& root) {
  SimWorld w;
  const config::CameraSection cam = config::read_camera_section(root.child("camera"));
  w.camera = {cam.intrinsics, cam.ee_T_cam};

  Table& t = w.scene.table;
  const Node table = root.child("table");
  t.height_m = table.number("height_m", -10.0, 10.0);
  t.centre_m = vector2(table, "centre_m");
  t.size_m = vector2(table, "size_m");
  if (!(t.size_m.x() > 0 && t.size_m.y() > 0)) table.fail("size_m", "must be positive");
  t.checker_m = table.number_or("checker_m", t.checker_m, 0.0, 10.0);
  t.colour_a = colour(table, "colour_a_bgr", t.colour_a);
  t.colour_b = colour(table, "colour_b_bgr", t.colour_b);

  SceneObject& o = w.scene.object;
  const Node object = root.child("object");
  o.shape = object.choice("shape", {"box", "cylinder"}) == "box" ? ObjectShape::box : ObjectShape::cylinder;
  const auto size = object.numbers("size_m", 3);
  o.size_m = Eigen::Vector3d(size[0], size[1], size[2]);
  if (!(o.size_m.array() > 1e-4).all() || !(o.size_m.array() < 10.0).all())
    object.fail("size_m", "every extent must be in (0.0001, 10) m");
  if (o.shape == ObjectShape::cylinder && o.size_m.x() != o.size_m.y())
    object.fail("size_m", "a cylinder's first two extents are its diameter and must be equal");
  o.position_m = vector2(object, "position_m");
  o.yaw_rad = object.number_or("yaw_rad", 0.0, -10.0, 10.0);
  o.colour = colour(object, "colour_bgr", o.colour);

  if (const auto light = root.optional_child("light")) {
    if (light->has("towards_light")) {
      const auto v = light->numbers("towards_light", 3);
      const Eigen::Vector3d d(v[0], v[1], v[2]);
      if (!(d.norm() > 1e-9)) light->fail("towards_light", "must not be zero");
      w.scene.light.towards_light = d.normalized();
    }
    w.scene.light.ambient = light->number_or("ambient", w.scene.light.ambient, 0.0, 1.0);
  }
  w.scene.background = colour(root, "background_bgr", w.scene.background);
  root.reject_unknown_keys();
  return w;
}

SimWorld load_sim_world(const std::string& path) {
  return read_sim_world(Node::load_file(path));
}

std::string sim_world_yaml(const SimWorld& w, const std::string& header) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::BeginMap;
  out << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
  config::emit_camera_section(out, {w.camera.intrinsics, w.camera.ee_T_cam});
  out << YAML::EndMap;
  const Table& t = w.scene.table;
  out << YAML::Key << "table" << YAML::Value << YAML::BeginMap << YAML::Key << "height_m" << YAML::Value
      << t.height_m << YAML::Key << "centre_m" << YAML::Value << YAML::Flow
      << std::vector<double>{t.centre_m.x(), t.centre_m.y()} << YAML::Key << "size_m" << YAML::Value
      << YAML::Flow << std::vector<double>{t.size_m.x(), t.size_m.y()} << YAML::Key << "checker_m"
      << YAML::Value << t.checker_m << YAML::Key << "colour_a_bgr" << YAML::Value << YAML::Flow
      << list(t.colour_a) << YAML::Key << "colour_b_bgr" << YAML::Value << YAML::Flow << list(t.colour_b)
      << YAML::EndMap;
  const SceneObject& o = w.scene.object;
  out << YAML::Key << "object" << YAML::Value << YAML::BeginMap << YAML::Key << "shape" << YAML::Value
      << (o.shape == ObjectShape::box ? "box" : "cylinder") << YAML::Key << "size_m" << YAML::Value
      << YAML::Flow << std::vector<double>{o.size_m.x(), o.size_m.y(), o.size_m.z()} << YAML::Key
      << "position_m" << YAML::Value << YAML::Flow << std::vector<double>{o.position_m.x(), o.position_m.y()}
      << YAML::Key << "yaw_rad" << YAML::Value << o.yaw_rad << YAML::Key << "colour_bgr" << YAML::Value
      << YAML::Flow << list(o.colour) << YAML::EndMap;
  const Light& l = w.scene.light;
  out << YAML::Key << "light" << YAML::Value << YAML::BeginMap << YAML::Key << "towards_light" << YAML::Value
      << YAML::Flow << std::vector<double>{l.towards_light.x(), l.towards_light.y(), l.towards_light.z()}
      << YAML::Key << "ambient" << YAML::Value << l.ambient << YAML::EndMap;
  out << YAML::Key << "background_bgr" << YAML::Value << YAML::Flow << list(w.scene.background);
  out << YAML::EndMap;
  std::ostringstream text;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);)
    text << "# " << line << "\n";
  text << out.c_str() << "\n";
  return text.str();
}

}  // namespace ildvs::sim
