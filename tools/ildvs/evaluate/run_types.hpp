// What `ildvs evaluate` knows about one task and one run, shared by the plan, both run modes and the report.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "control/state.hpp"
#include "core/types.hpp"
#include "demo/demo_task.hpp"
#include "eval/drop_model.hpp"
#include "eval/protocol.hpp"
#include "runs/demo_configs.hpp"
#include "sim/scene_file.hpp"

namespace ildvs::tools::evaluate {

// One task: its demonstrations, the demonstration whose final box is the goal (the authors': demonstration
// 0), the world fitted to them and the NODE model.
struct TaskSetup {
  std::string task;  // mouse | cup
  node_train::DemoSet demos;
  demo::DemoTask goal_demo;
  sim::SimWorld world;
  std::string world_file;
  std::string model_file;
  bool scores_drops = false;  // the cup task: the paper's drop success
  eval::DropModel drop;
};

struct RunSpec {
  std::size_t index = 0;  // in the plan
  std::string task;
  std::string scheme;  // dvs | iil | ildvs
  std::size_t position_index = 0;
  eval::ObjectOffset position;
  int trial = 0;
  std::uint64_t seed = 0;
  int start_demo = 0;  // the demonstration whose start the trial starts from
  Pose start;          // aimed at the object and perturbed
  Pose base_T_object;  // the moved object
  std::string run_dir;
  DemoConfigFiles files;  // this run's process configs (both modes read the same files)
  double horizon_s = 17.5;
};

// The robot's state every 10 ms from the start command on.
struct TraceSample {
  double t_s = 0.0;
  Pose measured;
  double eta_px = 0.0;          // the controller's (its features, predicted to the present)
  double feature_age_s = 0.0;   // of the features behind eta_px (−1: none yet)
  bool features_valid = false;  // they measured the target
  double eta_seen_px = 0.0;     // what a perfect detector sees from `measured` (NaN: not in view)
  control::State state = control::State::idle;
  double alpha = 0.0;
  double sigma_weight = 0.0;
};

struct RunResult {
  RunSpec spec;
  bool completed = false;  // the run started and lasted its horizon
  std::string failure;     // why not
  // Earlier attempts of this run that the host voided (host_timing.hpp), with their failures: kept in the
  // report, never scored.
  std::vector<std::string> voided_attempts;
  std::vector<TraceSample> trace;
  Pose final_pose;
  double converged_at_s = -1.0;  // when the controller entered `converged` (−1: never)
  std::uint64_t gate_interventions = 0;
  std::uint64_t frames = 0;
  std::uint64_t frames_without_features = 0;  // perception samples with valid = false
  std::uint32_t fault_bits = 0;
  std::string end_state;
  // The paper's metrics (eval/metrics.hpp): η from the controller's features at the end (NaN when it has no
  // fresh ones: the object left the view), δ and ε from the final pose.
  double eta_px = 0.0;
  double delta_cm = 0.0;  // NaN away from the trained position
  double epsilon_deg = 0.0;
  double t_converge_s = -1.0;  // from the η trace: from when on it stays below the threshold (−1: never)
  double feature_timeout_s = 0.1;  // the controller's: older features do not count
  eval::DropResult drop;
};

}  // namespace ildvs::tools::evaluate
