#include "common/dds_options.hpp"

#include <stdexcept>
#include <vector>

namespace ildvs::tools {

void add_dds_options(cli::ArgParser& args, DdsOptions& options) {
  args.option("--dds-config", options.settings_path, "DDS settings file (domain, Cyclone XML, QoS timings)")
      .option("--domain", options.domain, "DDS domain id, overriding the settings file (-1: keep it)");
}

void add_identity_option(cli::ArgParser& args, DdsOptions& options, dds::Role default_role) {
  options.identity = std::string(dds::role_name(default_role));
  std::vector<std::string> roles;
  for (dds::Role r : dds::kAllRoles)
    roles.emplace_back(dds::role_name(r));
  args.choice("--identity", options.identity, roles,
              "DDS Security identity to speak as (used when the settings enable security)");
}

dds::Role identity(const DdsOptions& options) {
  const auto role = dds::parse_role(options.identity);
  if (!role) throw std::invalid_argument("--identity must be one of " + dds::role_names());
  return *role;
}

dds::Settings load_settings(const DdsOptions& options) {
  dds::Settings s = dds::load_settings(options.settings_path);
  if (options.domain >= 0) {
    if (options.domain > 232) throw std::invalid_argument("--domain must be in [0, 232]");
    s.domain_id = options.domain;
  }
  return s;
}

}  // namespace ildvs::tools
