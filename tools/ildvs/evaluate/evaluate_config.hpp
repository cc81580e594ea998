// The schema of config/evaluate.yaml: the evaluation's protocol defaults and its models (start perturbation,
// injected detector faults, in-process latency, the drop model's object and tool), read strictly.
#pragma once

#include <string>
#include <vector>

#include "eval/drop_model.hpp"
#include "eval/protocol.hpp"
#include "vision/detector_faults.hpp"

namespace ildvs::tools::evaluate {

struct EvaluateConfig {
  std::string file;
  int goal_demo = 0;
  std::string goal_box =
      "rendered";  // rendered: the sim camera's view from the demonstrated final pose | recorded
  int trials = 3;
  double horizon_s = 17.5;
  std::string positions = "trained;paper";
  eval::StartPerturbation perturbation;
  std::string start_rule =
      "aim";  // aim: turn the demonstration's start to the object; carry: move it with the object
  vision::DetectorFaults faults;  // seed: set per trial
  double perception_latency_s = 0.025;
  int workers = 2;
  // hil: the controller's robot-feedback watchdog over the UDP bus (0: config/controld.yaml's own).
  double hil_feedback_timeout_s = 0.25;
  double object_radius_m = 0.012;
  Eigen::Vector3d tool_offset_m = Eigen::Vector3d::Zero();
};

// Throws config::ConfigError naming the file, line and key.
EvaluateConfig load_evaluate_config(const std::string& path);
// Every value, defaults included, as YAML that load_evaluate_config reads back to the same config.
std::string effective_config_yaml(const EvaluateConfig& config);

}  // namespace ildvs::tools::evaluate
