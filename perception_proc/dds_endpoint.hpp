// What perception's two DDS endpoints (the features publisher, the sim source's status reader) share: how
// one is made from a settings file and how it describes itself.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "config/yaml_config.hpp"
#include "dds/entity.hpp"
#include "dds/settings.hpp"

namespace ildvs::perception {

// "<what> (domain 0, settings /etc/ildvs/dds.yaml)".
inline std::string describe_dds(const std::string& what, const dds::Participant& participant,
                                const std::string& settings_path) {
  return what + " (domain " + std::to_string(participant.domain_id()) + ", settings " + settings_path + ")";
}

// A T made from the DDS settings file `settings_path` (the default one when empty). A configuration error
// passes as it is (it names the file, line and key); any other failure is prefixed with `what` and the path.
template <typename T>
std::unique_ptr<T> make_dds_endpoint(const std::string& what, const std::string& settings_path) {
  const std::string path = settings_path.empty() ? dds::default_settings_path() : settings_path;
  try {
    return std::make_unique<T>(path);
  } catch (const config::ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(what + " (settings " + path + "): " + e.what());
  }
}

}  // namespace ildvs::perception
