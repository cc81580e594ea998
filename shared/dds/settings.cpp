#include "dds/settings.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>

#include "config/config_location.hpp"
#include "config/yaml_print.hpp"
#include "dds/network_scope.hpp"

namespace ildvs::dds {
namespace {

std::int64_t ms_to_ns(double ms) {
  return static_cast<std::int64_t>(ms * 1e6);
}

double ns_to_ms(std::int64_t ns) {
  return static_cast<double>(ns) / 1e6;
}

SecuritySettings read_security(const config::Node& sec) {
  SecuritySettings s;
  s.enabled = sec.get<bool>("enabled");
  s.allow_unsecured_network = sec.get_or<bool>("allow_unsecured_network", s.allow_unsecured_network);
  s.dir = sec.path_or("dir", s.dir);
  if (s.enabled) {
    if (s.dir.empty()) sec.fail("dir", "required when security is enabled");
    std::error_code ec;
    if (!std::filesystem::is_directory(s.dir, ec))
      sec.fail("dir",
               "no such directory '" + s.dir + "' (make one with `ildvs security init " + s.dir + "`)");
  }
  return s;
}

}  // namespace

Settings read_settings(const config::Node& root) {
  Settings s;
  s.domain_id = root.get<int>("domain_id");
  // Cyclone maps domain d to UDP ports 7400 + 250 d (+ offsets): above 232 they leave the 16-bit range.
  if (s.domain_id < 0 || s.domain_id > 232) root.fail("domain_id", "must be in [0, 232]");
  s.cyclone_config = root.path("cyclone_config");
  if (!config::is_regular_file(s.cyclone_config))
    root.fail("cyclone_config", "no such file '" + s.cyclone_config + "'");
  if (auto qos = root.optional_child("qos")) {
    const auto timing = [&qos](const char* key, std::int64_t fallback_ns) {
      return ms_to_ns(qos->number_or(key, ns_to_ms(fallback_ns), 1, 60'000));
    };
    s.qos.features_deadline_ns = timing("features_deadline_ms", s.qos.features_deadline_ns);
    s.qos.features_lease_ns = timing("features_lease_ms", s.qos.features_lease_ns);
    s.qos.status_deadline_ns = timing("status_deadline_ms", s.qos.status_deadline_ns);
  }
  if (auto sec = root.optional_child("security")) s.security = read_security(*sec);
  // Cyclone's access-control plugin parses domain ids in the governance and permissions documents as 0..230.
  if (s.security.enabled && s.domain_id > 230)
    root.fail("domain_id", "must be in [0, 230] with DDS security on");
  if (!s.security.enabled && !s.security.allow_unsecured_network &&
      !is_loopback_only_config(s.cyclone_config))
    root.fail(
        "cyclone_config",
        "'" + s.cyclone_config +
            "' reaches the network, and DDS security is off: set security.enabled: true (with a set-up "
            "from `ildvs security init`), or security.allow_unsecured_network: true to run unprotected");
  root.reject_unknown_keys();
  return s;
}

Settings load_settings(const std::string& yaml_path) {
  return read_settings(config::Node::load_file(yaml_path));
}

std::string settings_yaml(const Settings& s, const std::string& header) {
  YAML::Emitter out;
  config::start_config_text(out);
  out << YAML::BeginMap;
  out << YAML::Key << "domain_id" << YAML::Value << s.domain_id;
  out << YAML::Key << "cyclone_config" << YAML::Value << s.cyclone_config;
  out << YAML::Key << "qos" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "features_deadline_ms" << YAML::Value << ns_to_ms(s.qos.features_deadline_ns);
  out << YAML::Key << "features_lease_ms" << YAML::Value << ns_to_ms(s.qos.features_lease_ns);
  out << YAML::Key << "status_deadline_ms" << YAML::Value << ns_to_ms(s.qos.status_deadline_ns);
  out << YAML::EndMap;
  out << YAML::Key << "security" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << s.security.enabled;
  if (!s.security.dir.empty()) out << YAML::Key << "dir" << YAML::Value << s.security.dir;
  out << YAML::Key << "allow_unsecured_network" << YAML::Value << s.security.allow_unsecured_network;
  out << YAML::EndMap;
  out << YAML::EndMap;
  return config::config_text(out, header);
}

std::string default_settings_path() {
  if (const char* env = std::getenv("ILDVS_DDS_CONFIG"); env && *env) return env;
  return (std::filesystem::path(config::config_dir()) / "dds.yaml").string();
}

}  // namespace ildvs::dds
