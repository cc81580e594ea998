#include "evaluate_config.hpp"

#include <yaml-cpp/yaml.h>

#include "config/detector_faults_section.hpp"
#include "config/yaml_config.hpp"
#include "config/yaml_print.hpp"

namespace ildvs::tools::evaluate {

EvaluateConfig load_evaluate_config(const std::string& path) {
  const config::Node root = config::Node::load_file(path);
  EvaluateConfig c;
  c.file = path;
  c.goal_demo = root.integer_or("goal_demo", c.goal_demo, 0, 1000);
  c.goal_box = root.choice_or("goal_box", c.goal_box, {"rendered", "recorded"});
  c.trials = root.integer_or("trials", c.trials, 1, 1000);
  c.horizon_s = root.number_or("horizon_s", c.horizon_s, 0.1, 600.0);
  c.positions = root.get_or<std::string>("positions", c.positions);
  try {
    (void)eval::parse_positions(c.positions);
  } catch (const std::invalid_argument& e) {
    root.fail("positions", e.what());
  }
  if (const auto s = root.optional_child("start")) {
    c.start_rule = s->choice_or("rule", c.start_rule, {"aim", "carry"});
    c.perturbation.position_m = s->number_or("position_m", c.perturbation.position_m, 0.0, 0.5);
    c.perturbation.angle_deg = s->number_or("angle_deg", c.perturbation.angle_deg, 0.0, 90.0);
  }
  if (const auto f = root.optional_child("detector_faults"))
    c.faults = config::read_detector_faults(*f, false);
  if (const auto i = root.optional_child("inprocess")) {
    c.perception_latency_s = i->number_or("perception_latency_s", c.perception_latency_s, 0.0, 1.0);
    c.workers = i->integer_or("workers", c.workers, 1, 64);
  }
  if (const auto h = root.optional_child("hil"))
    c.hil_feedback_timeout_s = h->number_or("feedback_timeout_s", c.hil_feedback_timeout_s, 0.0, 1.0);
  if (const auto d = root.optional_child("drop")) {
    c.object_radius_m = d->number_or("object_radius_m", c.object_radius_m, 1e-4, 0.5);
    if (d->has("tool_offset_m")) c.tool_offset_m = d->vector3("tool_offset_m");
  }
  root.reject_unknown_keys();
  return c;
}

std::string effective_config_yaml(const EvaluateConfig& c) {
  YAML::Emitter out;
  config::start_config_text(out);
  const auto key = [&out](const char* k) -> YAML::Emitter& { return out << YAML::Key << k << YAML::Value; };
  out << YAML::BeginMap;
  key("goal_demo") << c.goal_demo;
  key("goal_box") << c.goal_box;
  key("trials") << c.trials;
  key("horizon_s") << c.horizon_s;
  key("positions") << YAML::DoubleQuoted << c.positions;
  key("start") << YAML::BeginMap;
  key("rule") << c.start_rule;
  key("position_m") << c.perturbation.position_m;
  key("angle_deg") << c.perturbation.angle_deg;
  out << YAML::EndMap;
  key("detector_faults");
  config::emit_detector_faults(out, c.faults, false);
  key("inprocess") << YAML::BeginMap;
  key("perception_latency_s") << c.perception_latency_s;
  key("workers") << c.workers;
  out << YAML::EndMap;
  key("hil") << YAML::BeginMap;
  key("feedback_timeout_s") << c.hil_feedback_timeout_s;
  out << YAML::EndMap;
  key("drop") << YAML::BeginMap;
  key("object_radius_m") << c.object_radius_m;
  key("tool_offset_m") << YAML::Flow << config::as_list(c.tool_offset_m);
  out << YAML::EndMap;
  out << YAML::EndMap;
  return config::config_text(out, "effective configuration of ildvs evaluate, from " + c.file);
}

}  // namespace ildvs::tools::evaluate
