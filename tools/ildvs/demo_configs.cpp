#include "demo_configs.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "core/box_features.hpp"
#include "dds/settings.hpp"

namespace ildvs::tools {
namespace {

namespace fs = std::filesystem;

YAML::Node load(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

void save(const std::string& path, const YAML::Node& node, const std::string& comment) {
  std::ofstream out(path);
  YAML::Emitter e;
  e.SetDoublePrecision(12);
  e << node;
  if (!out || !(out << "# " << comment << "\n" << e.c_str() << "\n"))
    throw std::runtime_error(path + ": cannot write");
}

YAML::Node seq(std::initializer_list<double> v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const double x : v)
    n.push_back(x);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node camera_node(const sim::SimCamera& c, const YAML::Node& template_camera) {
  YAML::Node n = template_camera;  // keeps the controller's own keys (depth)
  const auto& k = c.intrinsics;
  n["fx"] = k.fx;
  n["fy"] = k.fy;
  n["cx"] = k.cx;
  n["cy"] = k.cy;
  n["width"] = k.width;
  n["height"] = k.height;
  const auto& p = c.ee_T_cam.position;
  const auto& q = c.ee_T_cam.orientation;
  n["ee_T_cam"]["position_m"] = seq({p.x(), p.y(), p.z()});
  n["ee_T_cam"]["quaternion_wxyz"] = seq({q.w(), q.x(), q.y(), q.z()});
  return n;
}

}  // namespace

DemoConfigFiles write_demo_configs(const DemoConfigInputs& in) {
  DemoConfigFiles f;
  f.dds = (fs::path(in.out_dir) / "dds.yaml").string();
  f.controld = (fs::path(in.out_dir) / "controld.yaml").string();
  f.perception = (fs::path(in.out_dir) / "perception.yaml").string();
  f.frames_dir = (fs::path(in.out_dir) / "frames").string();

  // DDS: the chosen settings with an absolute Cyclone XML path and the domain of this run.
  const dds::Settings settings = dds::load_settings(in.dds_settings);
  YAML::Node d = load(in.dds_settings);
  if (in.domain >= 0) d["domain_id"] = in.domain;
  if (!settings.cyclone_config.empty()) d["cyclone_config"] = settings.cyclone_config;
  if (!settings.security.dir.empty())
    d["security"]["dir"] = settings.security.dir;  // relative to the original
  save(f.dds, d, "DDS settings of this demo run (from " + in.dds_settings + ")");

  // Controller: the shipped config with the task's camera, start pose, goal box, workspace and scheme.
  const std::string controld_template = (fs::path(in.config_dir) / "controld.yaml").string();
  YAML::Node c = load(controld_template);
  c["camera"] = camera_node(in.world.camera, c["camera"]);
  const auto& size = in.world.scene.object.size_m;
  if (in.depth == "constant") {
    // The authors' "distance between EE and top of cup measured at the goal pose".
    c["camera"]["depth"]["mode"] = "constant";
    c["camera"]["depth"]["value_m"] = 0.17;
  } else if (in.depth == "table-plane") {
    // The object's mid-height above the world's table: what the box centre's ray aims at.
    c["camera"]["depth"]["mode"] = "table_plane";
    c["camera"]["depth"]["value_m"] = in.world.scene.table.height_m + 0.5 * size.z();
  } else if (in.depth != "object-size") {
    throw std::invalid_argument("depth '" + in.depth + "': expected object-size, constant or table-plane");
  } else {
    c["camera"]["depth"]["mode"] = "object_size";
    c["camera"]["depth"]["value_m"] =
        std::max(size.x(), size.y());  // the squared box's side is the longer one
  }
  const Pose& start = in.start ? *in.start : in.task.start;
  if (in.bus_backend == "udp" || in.bus_backend == "socketcan") {
    // ildvs-simrobot on loopback UDP or on a (virtual) CAN interface, pose protocol: the bus section of a
    // robot PC without CAN, or of one with it.
    YAML::Node bus;
    bus["backend"] = in.bus_backend;
    if (in.bus_backend == "udp") {
      bus["udp"]["local_port"] = in.udp_local_port;
      bus["udp"]["peer_port"] = in.udp_peer_port;
    } else {
      bus["interface"] = in.can_interface;
      bus["can_fd"] = false;
    }
    bus["protocol"] = "pose";
    c["bus"] = bus;
    // Feedback crosses a process and a socket here, on whatever machine runs the evaluation; a shared VM
    // without an RT kernel misses the robot PC's 20 ms now and then (config/evaluate.yaml, hil:).
    // Both watchdogs on the robot's feedback take it: the controller's (robot.feedback_timeout_s) and the bus
    // engine's (bus.feedback_timeout_ms), which latches feedback_timeout on its own; relaxing only the first
    // left the HIL runs on the bus's 20 ms (found by `ildvs fault run`, docs/faults.md).
    if (in.bus_feedback_timeout_s > 0.0) {
      c["robot"]["feedback_timeout_s"] = in.bus_feedback_timeout_s;
      c["bus"]["feedback_timeout_ms"] = in.bus_feedback_timeout_s * 1e3;
      c["bus"]["heartbeat_timeout_ms"] = std::max(300.0, 3 * in.bus_feedback_timeout_s * 1e3);
    }
  } else {
    c["bus"]["backend"] = "loopback";
    c["bus"]["loopback"]["initial_position_m"] =
        seq({start.position.x(), start.position.y(), start.position.z()});
    c["bus"]["loopback"]["initial_quaternion_wxyz"] =
        seq({start.orientation.w(), start.orientation.x(), start.orientation.y(), start.orientation.z()});
  }
  const Box& g = in.task.desired_box_px;
  c["control"]["scheme"] = in.scheme;
  c["control"]["sigma_split"] = in.sigma_split;
  if (!in.interaction.empty()) c["control"]["interaction"] = in.interaction;
  c["control"]["desired_from"] = "config";
  c["control"]["desired_box_px"] = seq({g.u_min, g.v_min, g.u_max, g.v_max});
  if (in.model_file.empty()) {
    c.remove("node");
  } else {
    c["node"]["model_file"] = in.model_file;
  }
  // A transient perception stall (this is a shared machine) holds and then resumes instead of ending the run.
  c["features"]["auto_resume"] = true;
  if (in.rt_priority >= 0) c["rt"]["priority"] = in.rt_priority;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (const auto& path : in.task.paths) {
    for (const auto& p : path) {
      lo = lo.cwiseMin(p.position);
      hi = hi.cwiseMax(p.position);
    }
  }
  lo.array() -= in.workspace_margin_m;
  hi.array() += in.workspace_margin_m;
  c["limits"]["workspace"]["min_m"] = seq({lo.x(), lo.y(), lo.z()});
  c["limits"]["workspace"]["max_m"] = seq({hi.x(), hi.y(), hi.z()});
  c["dds"]["settings"] = f.dds;
  for (const auto& [key, value] :
       {std::pair{"e0_px", &f.e0_px}, std::pair{"e1_px", &f.e1_px},
        std::pair{"converge_eta_px", &f.converge_eta_px}, std::pair{"lambda", &f.lambda_per_s}}) {
    if (!c["control"][key]) throw std::runtime_error(controld_template + ": control." + key + " is missing");
    *value = c["control"][key].as<double>();
  }
  if (!c["features"]["timeout_s"])
    throw std::runtime_error(controld_template + ": features.timeout_s is missing");
  f.features_timeout_s = c["features"]["timeout_s"].as<double>();
  save(f.controld, c,
       "ildvs-controld config of this demo run (from " + controld_template + ", task " + in.task.source +
           " demo " + std::to_string(in.task.demo_index) + ")");

  // Perception: the sim template with this world, the class, G1..G4 for the annotation and this run's DDS.
  const std::string perception_template = (fs::path(in.config_dir) / "perception-sim.yaml").string();
  YAML::Node p = load(perception_template);
  p["source"]["kind"] = "sim";
  p["source"]["scene"] = in.world_file;
  p["detector"]["color"]["class_name"] = in.class_name;
  p["target"]["class"] = in.class_name;
  const CornerFeatures gc = corner_features(g);
  YAML::Node desired(YAML::NodeType::Sequence);
  for (int i = 0; i < 8; ++i)
    desired.push_back(gc[i]);
  desired.SetStyle(YAML::EmitterStyle::Flow);
  if (in.annotate) {
    p["output"]["annotate"] = "images";
    p["output"]["annotate_path"] = f.frames_dir;
  } else {
    p["output"]["annotate"] = "none";
  }
  if (in.faults.any()) {
    p["faults"]["corner_jitter_px"] = in.faults.corner_jitter_px;
    p["faults"]["aspect_jitter"] = in.faults.aspect_jitter;
    p["faults"]["dropout_probability"] = in.faults.dropout_probability;
    p["faults"]["false_positive_probability"] = in.faults.false_positive_probability;
    p["faults"]["seed"] = static_cast<long long>(in.faults.seed % 2147483647ULL);
  }
  p["output"]["desired_corners"] = desired;
  p["publish"]["kind"] = "dds";
  p["publish"]["dds_settings"] = f.dds;
  save(f.perception, p, "ildvs-perception config of this demo run (from " + perception_template + ")");
  return f;
}

}  // namespace ildvs::tools
