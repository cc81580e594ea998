#include "evaluate_config.hpp"

#include <sstream>

#include "config/yaml_config.hpp"

namespace ildvs::tools::evaluate {

EvaluateConfig load_evaluate_config(const std::string& path) {
  const config::Node root = config::Node::load_file(path);
  EvaluateConfig c;
  c.file = path;
  const auto whole = [&root](const char* key, int fallback, int lo, int hi) {
    const int v = root.get_or<int>(key, fallback);
    if (v < lo || v > hi)
      root.fail(key,
                std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  };
  c.goal_demo = whole("goal_demo", c.goal_demo, 0, 1000);
  c.goal_box = root.choice_or("goal_box", c.goal_box, {"rendered", "recorded"});
  c.trials = whole("trials", c.trials, 1, 1000);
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
  if (const auto f = root.optional_child("detector_faults")) {
    c.faults.corner_jitter_px = f->number_or("corner_jitter_px", 0.0, 0.0, 100.0);
    c.faults.aspect_jitter = f->number_or("aspect_jitter", 0.0, 0.0, 0.49);
    c.faults.dropout_probability = f->number_or("dropout_probability", 0.0, 0.0, 1.0);
    c.faults.false_positive_probability = f->number_or("false_positive_probability", 0.0, 0.0, 1.0);
  }
  if (const auto i = root.optional_child("inprocess")) {
    c.perception_latency_s = i->number_or("perception_latency_s", c.perception_latency_s, 0.0, 1.0);
    c.workers = i->get_or<int>("workers", c.workers);
    if (c.workers < 1 || c.workers > 64) i->fail("workers", "must be in [1, 64]");
  }
  if (const auto h = root.optional_child("hil"))
    c.hil_feedback_timeout_s = h->number_or("feedback_timeout_s", c.hil_feedback_timeout_s, 0.0, 1.0);
  if (const auto d = root.optional_child("drop")) {
    c.object_radius_m = d->number_or("object_radius_m", c.object_radius_m, 1e-4, 0.5);
    if (d->has("tool_offset_m")) {
      const auto t = d->numbers("tool_offset_m", 3);
      c.tool_offset_m = {t[0], t[1], t[2]};
    }
  }
  root.reject_unknown_keys();
  return c;
}

std::string describe(const EvaluateConfig& c) {
  std::ostringstream s;
  s << "# effective configuration of ildvs evaluate, from " << c.file << "\n"
    << "goal_demo: " << c.goal_demo << "\ngoal_box: " << c.goal_box << "\ntrials: " << c.trials
    << "\nhorizon_s: " << c.horizon_s << "\npositions: \"" << c.positions
    << "\"\nstart:\n  rule: " << c.start_rule << "\n  position_m: " << c.perturbation.position_m
    << "\n  angle_deg: " << c.perturbation.angle_deg
    << "\ndetector_faults:\n  corner_jitter_px: " << c.faults.corner_jitter_px
    << "\n  aspect_jitter: " << c.faults.aspect_jitter
    << "\n  dropout_probability: " << c.faults.dropout_probability
    << "\n  false_positive_probability: " << c.faults.false_positive_probability
    << "\ninprocess:\n  perception_latency_s: " << c.perception_latency_s << "\n  workers: " << c.workers
    << "\nhil:\n  feedback_timeout_s: " << c.hil_feedback_timeout_s
    << "\ndrop:\n  object_radius_m: " << c.object_radius_m << "\n  tool_offset_m: [" << c.tool_offset_m.x()
    << ", " << c.tool_offset_m.y() << ", " << c.tool_offset_m.z() << "]\n";
  return s.str();
}

}  // namespace ildvs::tools::evaluate
