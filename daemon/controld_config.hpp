// The one configuration schema of ildvs-controld (config/controld.yaml): read with the strict YAML reader,
// checked for cross-field consistency, all before any thread starts. Errors are config::ConfigError naming
// file, line and key; the process turns them into exit code 2.
#pragma once

#include <memory>
#include <string>

#include "bus_section.hpp"
#include "command/rate_limit.hpp"
#include "config/yaml_config.hpp"
#include "control/controller.hpp"
#include "control/feature_screen.hpp"
#include "control/node_sigma.hpp"
#include "dds/settings.hpp"
#include "node/model.hpp"

namespace ildvs::controld {

struct RtConfig {
  int priority = 80;             // SCHED_FIFO priority of the control thread, 1..99
  int cpu = -1;                  // pin the control thread to this CPU; -1: no pinning
  bool lock_memory = true;       // mlockall(MCL_CURRENT | MCL_FUTURE)
  int prefault_stack_kib = 256;  // touched at start so the loop never page-faults on its stack
};

struct ControldConfig {
  std::string source_file;  // the YAML file this came from
  control::ControllerConfig control;
  control::FeatureLimits features;
  RtConfig rt;
  BusConfig bus;
  std::string model_file;         // absolute path of the NODE model; empty: none (DVS only)
  control::NodeSigmaParams node;  // how σ ends (node.end_fade_s)
  std::string desired_source;     // "config" or "model": where s* came from
  double status_rate_hz = 100.0;
  command::RateLimit command_rate;  // operator commands admitted per second (stops never limited)
  std::string dds_settings_file;    // absolute path of the DDS settings (config/dds.yaml)
  dds::Settings dds;
  std::shared_ptr<const node::NodeModel> model;  // loaded and checked from model_file; null when none
};

// Reads and validates `path`. Throws config::ConfigError (also for errors in the DDS settings or the model
// file, naming the key that points at them).
ControldConfig load_config(const std::string& path);

// The configuration (every value, defaults included) as YAML that load_config reads back to the same
// configuration, after `header` (a comment). The one printer of this schema: --print-config, the demo's and
// the tools' generated configs.
std::string config_yaml(const ControldConfig& config, const std::string& header);
// config_yaml with the header "effective configuration of ildvs-controld, from <source_file>".
std::string effective_config_yaml(const ControldConfig& config);

}  // namespace ildvs::controld
