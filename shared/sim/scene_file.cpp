#include "sim/scene_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <sstream>
#include <vector>

#include "config/camera_section.hpp"
#include "config/yaml_print.hpp"
#include "names/enum_names.hpp"

namespace ildvs::sim {
namespace {

using config::Node;

// A derived key must agree with what it is derived from to this much (the file keeps 10 digits).
constexpr double kDerivedTolerance = 1e-6;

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

constexpr names::EnumName<ObjectShape> object_shape_names[] = {
    {ObjectShape::box, "box"}, {ObjectShape::cylinder, "cylinder"}, {ObjectShape::cup, "cup"}};
static_assert(names::enum_names_complete(object_shape_names, ObjectShape::cup));

const char* shape_name(ObjectShape s) {
  return names::enum_name(object_shape_names, s, "box").data();
}

ObjectShape shape_of(const std::string& name) {
  if (name == "cylinder") return ObjectShape::cylinder;
  if (name == "cup") return ObjectShape::cup;
  return ObjectShape::box;
}

void read_cup(const Node& object, const Scene& scene, SceneObject& o) {
  const Node cup = object.child("cup");
  o.cup.bottom_diameter_m = cup.number("bottom_diameter_m", 1e-4, 10.0);
  o.cup.rim_width_m = cup.number("rim_width_m", 1e-5, 10.0);
  o.cup.floor_m = cup.number("floor_m", 0.0, 10.0);
  std::optional<Node> handle = cup.optional_child("handle");
  if (handle) {
    CupHandle& k = o.cup.handle.emplace();
    k.bottom_m = handle->number("bottom_m", 0.0, 10.0);
    k.top_m = handle->number("top_m", 0.0, 10.0);
    k.reach_m = handle->number("reach_m", 1e-5, 10.0);
    k.thickness_m = handle->number("thickness_m", 1e-5, 10.0);
  }
  if (const auto problem = cup_shape_problem(o)) {
    if (problem->key == "size_m") object.fail("size_m", problem->problem);
    if (problem->key.rfind("handle.", 0) == 0) handle->fail(problem->key.substr(7), problem->problem);
    cup.fail(problem->key, problem->problem);
  }
  if (const auto opening = object.optional_child("opening")) {
    const CupOpening expected = *cup_opening(scene);
    if ((opening->vector3("centre_m") - expected.centre_m).norm() > kDerivedTolerance) {
      std::ostringstream why;
      why << "does not match the cup (position_m and table.height_m + size_m[2] give ["
          << expected.centre_m.x() << ", " << expected.centre_m.y() << ", " << expected.centre_m.z()
          << "]); it is derived, not a setting";
      opening->fail("centre_m", why.str());
    }
    const double radius = opening->number("radius_m", 0.0, 10.0);
    if (std::abs(radius - expected.radius_m) > kDerivedTolerance) {
      std::ostringstream why;
      why << "does not match the cup (size_m[0]/2 - cup.rim_width_m = " << expected.radius_m
          << "); it is derived, not a setting";
      opening->fail("radius_m", why.str());
    }
  }
}

void emit_cup(YAML::Emitter& out, const Scene& scene) {
  const SceneObject& o = scene.object;
  const CupShape& c = o.cup;
  out << YAML::Key << "cup" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "bottom_diameter_m" << YAML::Value << c.bottom_diameter_m << YAML::Key << "rim_width_m"
      << YAML::Value << c.rim_width_m << YAML::Key << "floor_m" << YAML::Value << c.floor_m;
  if (c.handle) {
    out << YAML::Key << "handle" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "bottom_m"
        << YAML::Value << c.handle->bottom_m << YAML::Key << "top_m" << YAML::Value << c.handle->top_m
        << YAML::Key << "reach_m" << YAML::Value << c.handle->reach_m << YAML::Key << "thickness_m"
        << YAML::Value << c.handle->thickness_m << YAML::EndMap;
  }
  out << YAML::EndMap;
  const CupOpening opening = *cup_opening(scene);
  out << YAML::Key << "opening" << YAML::Comment("derived: the circle inside the rim, base frame");
  out << YAML::Value << YAML::BeginMap << YAML::Key << "centre_m" << YAML::Value << YAML::Flow
      << config::as_list(opening.centre_m) << YAML::Key << "radius_m" << YAML::Value << opening.radius_m
      << YAML::EndMap;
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
  o.shape = shape_of(object.choice("shape", {"box", "cylinder", "cup"}));
  o.size_m = object.vector3("size_m");
  if (!(o.size_m.array() > 1e-4).all() || !(o.size_m.array() < 10.0).all())
    object.fail("size_m", "every extent must be in (0.0001, 10) m");
  if (o.shape != ObjectShape::box && o.size_m.x() != o.size_m.y())
    object.fail("size_m", std::string("a ") + shape_name(o.shape) +
                              "'s first two extents are its diameter and must be equal");
  o.position_m = vector2(object, "position_m");
  o.yaw_rad = object.number_or("yaw_rad", o.yaw_rad, -10.0, 10.0);
  o.colour = colour(object, "colour_bgr", o.colour);
  if (o.shape == ObjectShape::cup) {
    read_cup(object, w.scene, o);
  } else {
    for (const char* key : {"cup", "opening"}) {
      if (object.has(key))
        object.fail(key, std::string("only a cup has it (shape is ") + shape_name(o.shape) + ")");
    }
  }

  if (const auto light = root.optional_child("light")) {
    if (light->has("towards_light")) {
      const Eigen::Vector3d d = light->vector3("towards_light");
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
      << shape_name(o.shape) << YAML::Key << "size_m" << YAML::Value << YAML::Flow
      << config::as_list(o.size_m) << YAML::Key << "position_m" << YAML::Value << YAML::Flow
      << std::vector<double>{o.position_m.x(), o.position_m.y()} << YAML::Key << "yaw_rad" << YAML::Value
      << o.yaw_rad << YAML::Key << "colour_bgr" << YAML::Value << YAML::Flow << list(o.colour);
  if (o.shape == ObjectShape::cup) emit_cup(out, w.scene);
  out << YAML::EndMap;
  const Light& l = w.scene.light;
  out << YAML::Key << "light" << YAML::Value << YAML::BeginMap << YAML::Key << "towards_light" << YAML::Value
      << YAML::Flow << config::as_list(l.towards_light) << YAML::Key << "ambient" << YAML::Value << l.ambient
      << YAML::EndMap;
  out << YAML::Key << "background_bgr" << YAML::Value << YAML::Flow << list(w.scene.background);
  out << YAML::EndMap;
  return config::config_text(out, header);
}

}  // namespace ildvs::sim
