// The DDS options every DDS tool shares (`ildvs topic`, demo, evaluate, fault, ildvs-dds-latency): the
// settings file (--dds-config), a domain override (--domain) and, for the tools that speak for themselves,
// the DDS Security identity (--identity).
#pragma once

#include <string>

#include "cli/args.hpp"
#include "dds/security.hpp"
#include "dds/settings.hpp"

namespace ildvs::tools {

struct DdsOptions {
  std::string settings_path = dds::default_settings_path();
  int domain = -1;                    // -1: the settings file's domain_id
  std::string identity = "observer";  // the DDS Security role (--identity), when the settings enable security
};

void add_dds_options(cli::ArgParser& args, DdsOptions& options);
// --identity ROLE for the tools that create their own participant: `default_role` is the one with the rights
// the tool needs (observer for the read-only tools, operator for `pub`).
void add_identity_option(cli::ArgParser& args, DdsOptions& options, dds::Role default_role);
dds::Role identity(const DdsOptions& options);
// Loads the settings file and applies --domain. Throws config::ConfigError (exit 2 in the callers) or
// std::invalid_argument (a domain out of range).
dds::Settings load_settings(const DdsOptions& options);

}  // namespace ildvs::tools
