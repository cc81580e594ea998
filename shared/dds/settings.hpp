// Where and how ildvs talks DDS: the domain id, the Cyclone DDS XML (loopback-only by default) and the QoS
// timings, read from one YAML file (config/dds.yaml) that every process and tool uses, so they cannot
// disagree.
#pragma once

#include <string>

#include "config/yaml_config.hpp"
#include "dds/qos.hpp"
#include "dds/security.hpp"

namespace ildvs::dds {

struct Settings {
  int domain_id = 0;
  std::string cyclone_config;  // absolute path of the Cyclone DDS XML; empty: Cyclone's own defaults
  QosTimings qos;
  SecuritySettings security;
};

// The schema of config/dds.yaml:
//   domain_id: 0                              # 0..232
//   cyclone_config: cyclonedds-loopback.xml   # relative to the YAML file
//   qos: {features_deadline_ms: 100, features_lease_ms: 500, status_deadline_ms: 100}
//   security: {enabled: false, dir: security, allow_unsecured_network: false}   # optional; dir relative to
//                                                                               # the YAML file
// Unknown keys, a domain out of range, a missing XML file or non-positive timings are ConfigErrors naming the
// key. So is a networked Cyclone XML (network_scope.hpp) without security, unless allow_unsecured_network.
Settings read_settings(const config::Node& root);
Settings load_settings(const std::string& yaml_path);

// The settings as a file read_settings reads back to the same settings (paths absolute), after `header`.
std::string settings_yaml(const Settings& settings, const std::string& header);

// The settings file a tool uses when none is given: $ILDVS_DDS_CONFIG; else dds.yaml in config::config_dir()
// (for a binary run from its build tree the checkout's config/, else the installed /etc/ildvs).
std::string default_settings_path();

}  // namespace ildvs::dds
