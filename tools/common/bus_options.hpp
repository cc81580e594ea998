// The command-line options every bus tool shares (ildvs-simrobot, ildvs bus-check): the config file whose
// `bus:` section describes the bus, and overrides for the few values a test or an operator changes per run.
#pragma once

#include <string>

#include "bus/bus_settings.hpp"
#include "cli/args.hpp"

namespace ildvs::tools {

struct BusOptions {
  std::string config;     // a YAML file with a top-level `bus:` map
  std::string backend;    // empty: from the file
  std::string interface;  // empty: from the file
  std::string protocol;   // empty: from the file
  std::string can_fd;     // "", "true" or "false"
  double rate_hz = 1000.0;
};

void add_bus_options(cli::ArgParser& args, BusOptions& options);

// Reads the section, applies the overrides and validates the result (bus load included). Throws
// config::ConfigError (file, line, key) or std::invalid_argument (an override makes the settings invalid).
bus::BusSettings load_bus_settings(const BusOptions& options);

}  // namespace ildvs::tools
