#include "controld_config.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "config/camera_section.hpp"
#include "config/yaml_config.hpp"
#include "config/yaml_print.hpp"
#include "core/box_features.hpp"
#include "node/model.hpp"
#include "safety/safety_gate.hpp"

namespace ildvs::controld {
namespace {

namespace fs = std::filesystem;
using config::Node;

// libfranka's Cartesian limits of the Panda (docs/design.md §5): nothing above them is ever a sensible
// configuration.
constexpr double max_linear_velocity = 1.7, max_linear_acceleration = 13.0, max_linear_jerk = 6500.0;
constexpr double max_angular_velocity = 2.5, max_angular_acceleration = 25.0, max_angular_jerk = 12500.0;

}  // namespace

namespace {

// Where the DDS settings are when the config has no dds.settings: beside it.
constexpr const char* kDefaultDdsSettings = "dds.yaml";

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

safety::MotionLimits motion_limits(const Node& n, std::string_view unit, std::string_view accel_unit,
                                   std::string_view jerk_unit, double vmax, double amax, double jmax) {
  const std::string v_key = "velocity_" + std::string(unit);
  const std::string axis_key = "velocity_axis_" + std::string(unit);
  const std::string a_key = "acceleration_" + std::string(accel_unit);
  const std::string j_key = "jerk_" + std::string(jerk_unit);
  safety::MotionLimits m;
  m.velocity_norm = n.number(v_key, 1e-6, vmax);
  m.velocity_axis = n.vector3(axis_key);
  for (int i = 0; i < 3; ++i) {
    if (!(m.velocity_axis[i] > 0.0)) n.fail(axis_key, "element " + std::to_string(i) + " must be positive");
    if (m.velocity_axis[i] > m.velocity_norm) {
      n.fail(axis_key, "element " + std::to_string(i) + " (" + number_text(m.velocity_axis[i]) +
                           ") exceeds " + v_key + " (" + number_text(m.velocity_norm) +
                           "): inconsistent limits, the axis limit would never apply");
    }
  }
  m.acceleration = n.number(a_key, 1e-6, amax);
  m.jerk = n.number(j_key, 1e-6, jmax);
  return m;
}

void read_camera(const Node& root, ControldConfig& c) {
  const Node cam = root.child("camera");
  const config::CameraSection section = config::read_camera_section(cam);
  auto& k = c.control.scheme.camera;
  k = section.intrinsics;
  c.control.scheme.ee_T_cam = section.ee_T_cam;
  const Node depth = cam.child("depth");
  auto& d = c.control.scheme.depth;
  d.kind = depth.enumeration("mode", depth_kind_names);
  // table_plane: a height in the base frame, which may be below its origin; the others: a length.
  d.value = d.kind == DepthPolicy::Kind::table_plane ? depth.number("value_m", -10.0, 10.0)
                                                     : depth.number("value_m", 1e-4, 100.0);
  d.min_depth_m = depth.number_or("min_depth_m", d.min_depth_m, 1e-4, 10.0);
  c.features.image_width = k.width;
  c.features.image_height = k.height;
}

void read_node(const Node& root, ControldConfig& c, std::shared_ptr<const node::NodeModel>& model) {
  const auto n = root.optional_child("node");
  if (!n) return;
  c.model_file = n->path_or("model_file", c.model_file);
  c.node.end_fade_s = n->number_or("end_fade_s", c.node.end_fade_s, 1e-3, 60.0);
  if (c.model_file.empty()) return;
  if (!config::is_regular_file(c.model_file)) n->fail("model_file", "no such file '" + c.model_file + "'");
  try {
    model = std::make_shared<const node::NodeModel>(node::load_model(c.model_file));
  } catch (const node::ModelFormatError& e) {
    n->fail("model_file", e.what());
  }
  const auto& cam = c.control.scheme.camera;
  if (model->image_width != cam.width || model->image_height != cam.height) {
    n->fail("model_file", "model was trained for " + number_text(model->image_width) + "x" +
                              number_text(model->image_height) + " images, camera is " +
                              std::to_string(cam.width) + "x" + std::to_string(cam.height));
  }
}

void read_control(const Node& root, ControldConfig& c, const node::NodeModel* model) {
  const Node n = root.child("control");
  auto& s = c.control.scheme;
  s.scheme = n.enumeration("scheme", scheme_names);
  s.split = n.enumeration_or("sigma_split", s.split, sigma_split_names);
  if (s.scheme != Scheme::dvs && model == nullptr)
    n.fail("scheme", "scheme " + config::name_of(s.scheme, scheme_names) + " needs node.model_file");
  s.law.lambda = n.number_or("lambda", s.law.lambda, 1e-6, 100.0);
  s.law.e0_px = n.number_or("e0_px", s.law.e0_px, 0.0, 1e4);
  s.law.e1_px = n.number_or("e1_px", s.law.e1_px, 0.0, 1e4);
  if (!(s.law.e1_px > s.law.e0_px))
    n.fail("e1_px", "must be greater than e0_px (" + number_text(s.law.e0_px) + ")");
  s.interaction = n.enumeration_or("interaction", s.interaction, interaction_model_names);
  s.law.primary = n.enumeration_or("primary_law", s.law.primary, primary_law_names);
  c.control.belief_gain_per_s = n.number_or("belief_gain_per_s", c.control.belief_gain_per_s, 0.0, 100.0);
  c.control.belief_position_gain_per_s =
      n.number_or("belief_position_gain_per_s", c.control.belief_position_gain_per_s, 0.0, 100.0);
  c.control.converge_eta_px = n.number_or("converge_eta_px", c.control.converge_eta_px, 1e-6, 1e4);
  c.control.converge_dwell_s = n.number_or("converge_dwell_s", c.control.converge_dwell_s, 0.0, 60.0);
  c.desired_source = n.choice("desired_from", {"config", "model"});
  Box desired;
  if (c.desired_source == "model") {
    if (model == nullptr) n.fail("desired_from", "'model' needs node.model_file");
    if (n.has("desired_box_px"))
      n.fail("desired_box_px", "not used with desired_from: model (remove one of them)");
    desired = model->desired_box_px;
  } else {
    const auto b = n.numbers("desired_box_px", 4);
    desired = {b[0], b[1], b[2], b[3]};
  }
  // The desired box is a squared box like the features: a goal the border clips squares to a box beyond it,
  // so it is held to the features' sanity bound (one image size beyond each border), not to the image.
  const auto& cam = s.camera;
  if (!is_valid(desired) || desired.u_min < -cam.width || desired.v_min < -cam.height ||
      desired.u_max > 2.0 * cam.width || desired.v_max > 2.0 * cam.height) {
    n.fail(c.desired_source == "model" ? "desired_from" : "desired_box_px",
           "desired box must have positive size and lie within one image size of the " +
               std::to_string(cam.width) + "x" + std::to_string(cam.height) + " image");
  }
  c.control.desired = corner_features(desired);
}

void read_limits(const Node& root, ControldConfig& c) {
  const Node n = root.child("limits");
  auto& g = c.control.gate;
  g.linear = motion_limits(n.child("linear"), "m_s", "m_s2", "m_s3", max_linear_velocity,
                           max_linear_acceleration, max_linear_jerk);
  g.angular = motion_limits(n.child("angular"), "rad_s", "rad_s2", "rad_s3", max_angular_velocity,
                            max_angular_acceleration, max_angular_jerk);
  const Node ws = n.child("workspace");
  g.workspace.min = ws.vector3("min_m");
  g.workspace.max = ws.vector3("max_m");
  c.control.workspace_fault_margin_m =
      ws.number_or("fault_margin_m", c.control.workspace_fault_margin_m, 0.0, 1.0);
  for (int i = 0; i < 3; ++i) {
    if (!(g.workspace.max[i] > g.workspace.min[i])) {
      ws.fail("max_m", "element " + std::to_string(i) + " must be greater than min_m's: inconsistent limits");
    }
  }
  g.wall_brake_fraction = n.number_or("wall_brake_fraction", g.wall_brake_fraction, 0.01, 1.0);
  c.control.hold_decel_s = n.number("hold_decel_s", 1e-3, 60.0);
  const double dt = c.control.period_s();
  for (const auto& [name, m] : {std::pair{"linear", g.linear}, std::pair{"angular", g.angular}}) {
    const double needed = safety::stop_time_bound(m, dt);
    if (c.control.hold_decel_s < needed) {
      n.fail("hold_decel_s",
             number_text(c.control.hold_decel_s) + " s is shorter than the worst-case stop time " +
                 number_text(needed) + " s of limits." + name +
                 " (v/a + 3a/j + 2 periods): inconsistent limits; raise it or the acceleration/jerk");
    }
  }
}

void read_dds(const Node& root, ControldConfig& c) {
  if (const auto n = root.optional_child("dds")) {
    c.dds_settings_file = n->path_or("settings", kDefaultDdsSettings);
    if (!config::is_regular_file(c.dds_settings_file))
      n->fail("settings", "no such file '" + c.dds_settings_file + "'");
  } else {
    c.dds_settings_file = root.resolve(kDefaultDdsSettings);
    if (!config::is_regular_file(c.dds_settings_file))
      root.fail("dds", "no dds.settings and no '" + c.dds_settings_file + "'");
  }
  c.dds = dds::load_settings(c.dds_settings_file);  // its own errors name its own file and key
}

}  // namespace

ControldConfig load_config(const std::string& path) {
  const Node root = Node::load_file(path);
  ControldConfig c;
  c.source_file = fs::absolute(path).lexically_normal().string();

  const Node loop = root.child("loop");
  c.control.rate_hz = loop.number("rate_hz", 1.0, 10000.0);
  if (loop.has("overrun_fault_streak")) {
    loop.fail("overrun_fault_streak",
              "replaced by max_late_periods (one late cycle) and overrun_fault_count within overrun_window_s "
              "(docs/design.md §5.3): a streak of consecutive overruns could be dodged by one on-time cycle");
  }
  auto& timing = c.control.timing;
  const double period_ns = 1e9 / c.control.rate_hz;
  const double late_periods =
      loop.number_or("max_late_periods", static_cast<double>(timing.max_late_ns) / period_ns, 1.0, 1e6);
  timing.max_late_ns = std::llround(late_periods * period_ns);
  timing.overrun_count = static_cast<std::uint32_t>(
      loop.integer_or("overrun_fault_count", static_cast<int>(timing.overrun_count), 1,
                      static_cast<int>(control::TimingWatch::max_overrun_count)));
  timing.window_ns = std::llround(
      loop.number_or("overrun_window_s", static_cast<double>(timing.window_ns) * 1e-9, 1e-3, 60.0) * 1e9);

  if (const auto rt = root.optional_child("rt")) {
    c.rt.priority = rt->integer_or("priority", c.rt.priority, 0, 99);
    c.rt.cpu = rt->integer_or("cpu", c.rt.cpu, -1, 1023);
    c.rt.lock_memory = rt->get_or<bool>("lock_memory", c.rt.lock_memory);
    c.rt.prefault_stack_kib = rt->integer_or("prefault_stack_kib", c.rt.prefault_stack_kib, 0, 65536);
  }

  read_camera(root, c);
  std::shared_ptr<const node::NodeModel> model;
  read_node(root, c, model);
  read_control(root, c, model.get());
  c.model = model;

  const Node f = root.child("features");
  c.control.feature_timeout_s = f.number("timeout_s", 1e-3, 10.0);
  c.features.max_age_s = f.number_or("max_age_s", c.features.max_age_s, 1e-3, 10.0);
  c.features.max_future_s = f.number_or("max_future_s", c.features.max_future_s, 0.0, 1.0);
  c.features.margin_px = f.number_or("margin_px", c.features.margin_px, 0.0, 1000.0);
  c.features.min_box_px = f.number_or("min_box_px", c.features.min_box_px, 0.0, 1000.0);
  c.control.predict_features = f.get_or<bool>("predict", c.control.predict_features);
  c.control.auto_resume = f.get_or<bool>("auto_resume", c.control.auto_resume);

  const Node robot = root.child("robot");
  c.control.feedback_timeout_s = robot.number("feedback_timeout_s", 1e-4, 10.0);
  c.control.max_tracking_error_m =
      robot.number_or("max_tracking_error_m", c.control.max_tracking_error_m, 1e-4, 10.0);
  c.control.measured_speed_window_s =
      robot.number_or("measured_speed_window_s", c.control.measured_speed_window_s, 1e-3, 1.0);
  c.control.measured_speed_margin =
      robot.number_or("measured_speed_margin", c.control.measured_speed_margin, 0.0, 1e3);
  if (c.control.feedback_timeout_s < c.control.period_s()) {
    robot.fail("feedback_timeout_s",
               "shorter than one control period (" + number_text(c.control.period_s()) + " s)");
  }

  read_limits(root, c);

  if (const auto st = root.optional_child("status")) {
    c.status_rate_hz = st->number_or("rate_hz", c.status_rate_hz, 50.0, 10000.0);
    if (c.status_rate_hz > c.control.rate_hz) {
      st->fail("rate_hz", "above loop.rate_hz (" + number_text(c.control.rate_hz) + ")");
    }
  }

  if (const auto cmd = root.optional_child("commands")) {
    c.command_rate.per_s = cmd->number_or("rate_limit_per_s", c.command_rate.per_s, 0.1, 1000.0);
    c.command_rate.burst = cmd->number_or("burst", c.command_rate.burst, 1.0, 1000.0);
  }

  c.bus = read_bus_config(root.child("bus"), c.control.rate_hz);
  if (c.bus.backend == "loopback" && !c.control.gate.workspace.contains(c.bus.loopback.initial.position)) {
    root.child("bus").child("loopback").fail("initial_position_m", "outside limits.workspace");
  }
  read_dds(root, c);

  root.reject_unknown_keys();
  return c;
}

std::string effective_config_yaml(const ControldConfig& c) {
  return config_yaml(c, "effective configuration of ildvs-controld, from " + c.source_file);
}

std::string config_yaml(const ControldConfig& c, const std::string& header) {
  const auto vec = [](const Eigen::Vector3d& v) { return config::as_list(v); };
  const auto& k = c.control.scheme.camera;
  const auto& s = c.control.scheme;
  YAML::Emitter out;
  config::start_config_text(out);
  out << YAML::BeginMap;
  out << YAML::Key << "loop" << YAML::Value << YAML::BeginMap << YAML::Key << "rate_hz" << YAML::Value
      << c.control.rate_hz << YAML::Key << "max_late_periods" << YAML::Value
      << static_cast<double>(c.control.timing.max_late_ns) * c.control.rate_hz * 1e-9 << YAML::Key
      << "overrun_fault_count" << YAML::Value << c.control.timing.overrun_count << YAML::Key
      << "overrun_window_s" << YAML::Value << static_cast<double>(c.control.timing.window_ns) * 1e-9
      << YAML::EndMap;
  out << YAML::Key << "rt" << YAML::Value << YAML::BeginMap << YAML::Key << "priority" << YAML::Value
      << c.rt.priority << YAML::Key << "cpu" << YAML::Value << c.rt.cpu << YAML::Key << "lock_memory"
      << YAML::Value << c.rt.lock_memory << YAML::Key << "prefault_stack_kib" << YAML::Value
      << c.rt.prefault_stack_kib << YAML::EndMap;
  out << YAML::Key << "camera" << YAML::Value << YAML::BeginMap;
  config::emit_camera_section(out, {k, s.ee_T_cam});
  out << YAML::Key << "depth" << YAML::Value << YAML::BeginMap << YAML::Key << "mode" << YAML::Value
      << config::name_of(s.depth.kind, depth_kind_names) << YAML::Key << "value_m" << YAML::Value
      << s.depth.value << YAML::Key << "min_depth_m" << YAML::Value << s.depth.min_depth_m << YAML::EndMap;
  out << YAML::EndMap;
  if (!c.model_file.empty()) {
    out << YAML::Key << "node" << YAML::Value << YAML::BeginMap << YAML::Key << "model_file" << YAML::Value
        << c.model_file << YAML::Key << "end_fade_s" << YAML::Value << c.node.end_fade_s << YAML::EndMap;
  }
  const Box d = box_from_corners(c.control.desired);
  out << YAML::Key << "control" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "scheme" << YAML::Value << config::name_of(s.scheme, scheme_names) << YAML::Key
      << "sigma_split" << YAML::Value << config::name_of(s.split, sigma_split_names) << YAML::Key
      << "primary_law" << YAML::Value << config::name_of(s.law.primary, primary_law_names) << YAML::Key
      << "interaction" << YAML::Value << config::name_of(s.interaction, interaction_model_names) << YAML::Key
      << "lambda" << YAML::Value << s.law.lambda << YAML::Key << "e0_px" << YAML::Value << s.law.e0_px
      << YAML::Key << "e1_px" << YAML::Value << s.law.e1_px << YAML::Key << "belief_gain_per_s" << YAML::Value
      << c.control.belief_gain_per_s << YAML::Key << "belief_position_gain_per_s" << YAML::Value
      << c.control.belief_position_gain_per_s << YAML::Key << "converge_eta_px" << YAML::Value
      << c.control.converge_eta_px << YAML::Key << "converge_dwell_s" << YAML::Value
      << c.control.converge_dwell_s;
  out << YAML::Key << "desired_from" << YAML::Value << "config";
  out << YAML::Key << "desired_box_px" << YAML::Value << YAML::Flow
      << std::vector<double>{d.u_min, d.v_min, d.u_max, d.v_max};
  if (c.desired_source == "model") out << YAML::Comment("taken from the model file");
  out << YAML::EndMap;
  out << YAML::Key << "features" << YAML::Value << YAML::BeginMap << YAML::Key << "timeout_s" << YAML::Value
      << c.control.feature_timeout_s << YAML::Key << "max_age_s" << YAML::Value << c.features.max_age_s
      << YAML::Key << "max_future_s" << YAML::Value << c.features.max_future_s << YAML::Key << "margin_px"
      << YAML::Value << c.features.margin_px << YAML::Key << "min_box_px" << YAML::Value
      << c.features.min_box_px << YAML::Key << "predict" << YAML::Value << c.control.predict_features
      << YAML::Key << "auto_resume" << YAML::Value << c.control.auto_resume << YAML::EndMap;
  out << YAML::Key << "robot" << YAML::Value << YAML::BeginMap << YAML::Key << "feedback_timeout_s"
      << YAML::Value << c.control.feedback_timeout_s << YAML::Key << "max_tracking_error_m" << YAML::Value
      << c.control.max_tracking_error_m << YAML::Key << "measured_speed_window_s" << YAML::Value
      << c.control.measured_speed_window_s << YAML::Key << "measured_speed_margin" << YAML::Value
      << c.control.measured_speed_margin << YAML::EndMap;
  const auto& g = c.control.gate;
  const auto emit_motion = [&](const char* name, const safety::MotionLimits& m, const char* u, const char* au,
                               const char* ju) {
    out << YAML::Key << name << YAML::Value << YAML::BeginMap << YAML::Key << (std::string("velocity_") + u)
        << YAML::Value << m.velocity_norm << YAML::Key << (std::string("velocity_axis_") + u) << YAML::Value
        << YAML::Flow << vec(m.velocity_axis) << YAML::Key << (std::string("acceleration_") + au)
        << YAML::Value << m.acceleration << YAML::Key << (std::string("jerk_") + ju) << YAML::Value << m.jerk
        << YAML::EndMap;
  };
  out << YAML::Key << "limits" << YAML::Value << YAML::BeginMap;
  emit_motion("linear", g.linear, "m_s", "m_s2", "m_s3");
  emit_motion("angular", g.angular, "rad_s", "rad_s2", "rad_s3");
  out << YAML::Key << "workspace" << YAML::Value << YAML::BeginMap << YAML::Key << "min_m" << YAML::Value
      << YAML::Flow << vec(g.workspace.min) << YAML::Key << "max_m" << YAML::Value << YAML::Flow
      << vec(g.workspace.max) << YAML::Key << "fault_margin_m" << YAML::Value
      << c.control.workspace_fault_margin_m << YAML::EndMap;
  out << YAML::Key << "wall_brake_fraction" << YAML::Value << g.wall_brake_fraction << YAML::Key
      << "hold_decel_s" << YAML::Value << c.control.hold_decel_s << YAML::EndMap;
  out << YAML::Key << "status" << YAML::Value << YAML::BeginMap << YAML::Key << "rate_hz" << YAML::Value
      << c.status_rate_hz << YAML::EndMap;
  out << YAML::Key << "commands" << YAML::Value << YAML::BeginMap << YAML::Key << "rate_limit_per_s"
      << YAML::Value << c.command_rate.per_s << YAML::Key << "burst" << YAML::Value << c.command_rate.burst
      << YAML::EndMap;
  emit_bus_config(out, c.bus);
  out << YAML::Key << "dds" << YAML::Value << YAML::BeginMap << YAML::Key << "settings" << YAML::Value
      << c.dds_settings_file << YAML::EndMap;
  out << YAML::EndMap;
  return config::config_text(out, header);
}

}  // namespace ildvs::controld
