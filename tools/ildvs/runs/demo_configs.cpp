#include "runs/demo_configs.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <utility>

#include "bus/bus_config.hpp"
#include "controld_config.hpp"
#include "core/box_features.hpp"
#include "dds/settings.hpp"
#include "perception_config.hpp"

namespace ildvs::tools {
namespace {

namespace fs = std::filesystem;

void save(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out || !(out << text)) throw std::runtime_error(path + ": cannot write");
}

template <typename E, std::size_t N>
E named(const std::string& what, const std::string& name, const names::EnumName<E> (&names)[N]) {
  if (const auto v = config::value_of(name, names)) return *v;
  throw std::invalid_argument(what + " '" + name + "': expected one of " + config::names_list(names));
}

// The controller's corners' depth for the task's object (docs/design.md §3.2).
DepthPolicy depth_policy(const std::string& depth, const sim::Scene& scene, DepthPolicy policy) {
  const auto& size = scene.object.size_m;
  if (depth == "constant") {
    // The authors' "distance between EE and top of cup measured at the goal pose".
    policy.kind = DepthPolicy::Kind::constant;
    policy.value = 0.17;
  } else if (depth == "table-plane") {
    // The object's mid-height above the world's table: what the box centre's ray aims at.
    policy.kind = DepthPolicy::Kind::table_plane;
    policy.value = scene.table.height_m + 0.5 * size.z();
  } else if (depth == "object-size") {
    policy.kind = DepthPolicy::Kind::object_size;
    policy.value = std::max(size.x(), size.y());  // the squared box's side is the longer one
  } else {
    throw std::invalid_argument("depth '" + depth + "': expected object-size, constant or table-plane");
  }
  return policy;
}

// ildvs-simrobot on loopback UDP or on a (virtual) CAN interface, pose protocol: the bus section of a robot
// PC without CAN, or of one with it.
bus::BusSettings simrobot_bus(const DemoConfigInputs& in, double rate_hz) {
  bus::BusSettings b = bus::default_bus_settings(rate_hz);
  b.protocol = bus::Protocol::pose;
  b.can_fd = false;
  if (in.bus_backend == "udp") {
    b.transport.kind = bus::TransportKind::udp;
    b.transport.udp_local_port = static_cast<std::uint16_t>(in.udp_local_port);
    b.transport.udp_peer_port = static_cast<std::uint16_t>(in.udp_peer_port);
  } else {
    b.transport.kind = bus::TransportKind::socketcan;
    b.transport.interface = in.can_interface;
  }
  return b;
}

}  // namespace

DemoConfigInputs demo_config_inputs(std::string out_dir, const std::string& source_dir,
                                    std::string dds_settings, int domain, std::string world_file,
                                    sim::SimWorld world, demo::DemoTask task, std::string class_name,
                                    std::string scheme, std::string sigma_split) {
  DemoConfigInputs in;
  in.out_dir = std::move(out_dir);
  in.config_dir = source_dir + "/config";
  in.dds_settings = std::move(dds_settings);
  in.domain = domain;
  in.world_file = std::move(world_file);
  in.world = std::move(world);
  in.task = std::move(task);
  in.class_name = std::move(class_name);
  in.scheme = std::move(scheme);
  in.sigma_split = std::move(sigma_split);
  return in;
}

DemoConfigFiles write_demo_configs(const DemoConfigInputs& in) {
  DemoConfigFiles f;
  f.dds = (fs::path(in.out_dir) / "dds.yaml").string();
  f.controld = (fs::path(in.out_dir) / "controld.yaml").string();
  f.perception = (fs::path(in.out_dir) / "perception.yaml").string();
  f.frames_dir = (fs::path(in.out_dir) / "frames").string();

  // DDS: the chosen settings (paths made absolute by the schema) on the domain of this run.
  dds::Settings settings = dds::load_settings(in.dds_settings);
  if (in.domain >= 0) settings.domain_id = in.domain;
  save(f.dds, dds::settings_yaml(settings, "DDS settings of this demo run (from " + in.dds_settings + ")"));

  // Controller: the shipped config, read by its schema, with the task's camera, start pose, goal box,
  // workspace and scheme, written by the same schema.
  const std::string controld_template = (fs::path(in.config_dir) / "controld.yaml").string();
  controld::ControldConfig c = controld::load_config(controld_template);
  auto& scheme = c.control.scheme;
  scheme.camera = in.world.camera.intrinsics;
  scheme.ee_T_cam = in.world.camera.ee_T_cam;
  c.features.image_width = scheme.camera.width;
  c.features.image_height = scheme.camera.height;
  scheme.depth = depth_policy(in.depth, in.world.scene, scheme.depth);
  const Pose& start = in.start ? *in.start : in.task.start;
  if (in.bus_backend == "udp" || in.bus_backend == "socketcan") {
    c.bus.backend = in.bus_backend;
    c.bus.hardware = simrobot_bus(in, c.control.rate_hz);
    // Feedback crosses a process and a socket here, on whatever machine runs the evaluation; a shared VM
    // without an RT kernel misses the robot PC's 20 ms now and then (config/evaluate.yaml, hil:).
    // Both watchdogs on the robot's feedback take it: the controller's (robot.feedback_timeout_s) and the bus
    // engine's (bus.feedback_timeout_ms), which latches feedback_timeout on its own; relaxing only the first
    // left the HIL runs on the bus's 20 ms (found by `ildvs fault run`, docs/faults.md).
    if (in.bus_feedback_timeout_s > 0.0) {
      c.control.feedback_timeout_s = in.bus_feedback_timeout_s;
      c.bus.hardware.feedback_timeout_ns = std::llround(in.bus_feedback_timeout_s * 1e9);
      c.bus.hardware.heartbeat_timeout_ns = std::llround(std::max(0.3, 3 * in.bus_feedback_timeout_s) * 1e9);
    }
  } else {
    c.bus.backend = "loopback";
    c.bus.loopback.initial = start;
  }
  const Box& g = in.task.desired_box_px;
  scheme.scheme = named("scheme", in.scheme, scheme_names);
  scheme.split = named("sigma split", in.sigma_split, sigma_split_names);
  if (!in.interaction.empty())
    scheme.interaction = named("interaction", in.interaction, interaction_model_names);
  c.desired_source = "config";
  c.control.desired = corner_features(g);
  c.model_file = in.model_file;
  // A transient perception stall (this is a shared machine) holds and then resumes instead of ending the run.
  c.control.auto_resume = true;
  c.control.timing.max_late_ns = std::llround(std::max(in.max_late_s, in.bus_feedback_timeout_s) * 1e9);
  c.control.timing.overrun_count = in.overrun_fault_count;
  if (in.rt_priority >= 0) c.rt.priority = in.rt_priority;
  if (in.rt_cpu >= 0) c.rt.cpu = in.rt_cpu;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (const auto& path : in.task.paths) {
    for (const auto& p : path) {
      lo = lo.cwiseMin(p.position);
      hi = hi.cwiseMax(p.position);
    }
  }
  lo.array() -= in.workspace_margin_m;
  hi.array() += in.workspace_margin_m;
  c.control.gate.workspace.min = lo;
  c.control.gate.workspace.max = hi;
  c.dds_settings_file = f.dds;
  f.e0_px = scheme.law.e0_px;
  f.e1_px = scheme.law.e1_px;
  f.converge_eta_px = c.control.converge_eta_px;
  f.lambda_per_s = scheme.law.lambda;
  f.features_timeout_s = c.control.feature_timeout_s;
  save(f.controld, controld::config_yaml(c, "ildvs-controld config of this demo run (from " +
                                                controld_template + ", task " + in.task.source + " demo " +
                                                std::to_string(in.task.demo_index) + ")"));

  // Perception: the sim template, read by its schema, with this world, the class, G1..G4 for the annotation
  // and this run's DDS.
  const std::string perception_template = (fs::path(in.config_dir) / "perception-sim.yaml").string();
  perception::PerceptionConfig p = perception::load_perception_config(perception_template);
  p.source.kind = perception::SourceConfig::Kind::sim;
  p.source.sim.scene = in.world_file;
  p.source.sim.world = in.world;
  p.source.width = in.world.camera.intrinsics.width;
  p.source.height = in.world.camera.intrinsics.height;
  p.detector.color.class_name = in.class_name;
  p.detector.class_names = {in.class_name};
  p.target.class_name = in.class_name;
  p.target.class_id = 0;
  const CornerFeatures gc = corner_features(g);
  std::array<double, 8> desired{};
  for (int i = 0; i < 8; ++i)
    desired[static_cast<std::size_t>(i)] = gc[i];
  p.output.desired_corners = desired;
  if (in.annotate) {
    p.output.annotate = perception::OutputConfig::Annotate::images;
    p.output.annotate_path = f.frames_dir;
  } else {
    p.output.annotate = perception::OutputConfig::Annotate::none;
  }
  if (in.faults.any()) {
    p.faults = in.faults;
    p.faults.seed = in.faults.seed % 2147483647ULL;  // the schema's seed range
  }
  p.publish.kind = perception::PublishConfig::Kind::dds;
  p.publish.dds_settings = f.dds;
  save(f.perception, perception::config_yaml(
                         p, "ildvs-perception config of this demo run (from " + perception_template + ")"));

  // Every file through its schema's checks before any process starts (a bad one names its file, line and
  // key).
  if (in.check_written) {
    (void)controld::load_config(f.controld);
    (void)perception::load_perception_config(f.perception);
  }
  return f;
}

}  // namespace ildvs::tools
