// The runs of one `ildvs evaluate` invocation and the files each one needs: the task (demonstrations, world,
// model, drop model), one run per scheme × position × trial, each trial's start and fault seed (the same for
// every scheme, so the schemes are compared on the same trials), the moved worlds and each run's configs.
#pragma once

#include <string>
#include <vector>

#include "evaluate_config.hpp"
#include "run_types.hpp"

namespace ildvs::tools::evaluate {

struct PlanOptions {
  std::string task = "cup";
  std::vector<std::string> schemes{"dvs", "iil", "ildvs"};
  std::vector<eval::ObjectOffset> positions;
  int trials = 3;
  std::uint64_t seed = 1;
  double horizon_s = 17.5;
  std::string sigma_split = "paper";
  std::string depth = "table-plane";  // table-plane | object-size | constant (ildvs demo --help)
  std::string interaction;            // empty: the controld template's
  std::string out_dir;                // absolute
  std::string source_dir;             // the checkout: data/demos, config/
  std::string model_file;             // absolute
  std::string dds_settings;
  int domain = -1;
  EvaluateConfig config;
};

// Reads the demonstrations and the world. Throws std::runtime_error (or a config/CSV error) naming the file.
TaskSetup load_task(const PlanOptions& options);

// Every run, in the order they are reported (scheme, position, trial), with the moved worlds written to
// <out>/worlds/. Throws std::runtime_error when a start cannot see the object or leaves the workspace.
std::vector<RunSpec> make_plan(const TaskSetup& setup, const PlanOptions& options);

// Writes the run's configs into spec.run_dir (and fills spec.files). bus: "loopback" (in-process) or "udp"
// (over the real processes, with the controller's and the robot's ports).
void write_run_files(RunSpec& spec, const TaskSetup& setup, const PlanOptions& options,
                     const std::string& bus, int udp_local_port = 0, int udp_peer_port = 0);

}  // namespace ildvs::tools::evaluate
