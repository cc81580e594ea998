#include "dds/security_mode.hpp"

#include <cstdio>
#include <mutex>
#include <set>
#include <stdexcept>

#include "dds/network_scope.hpp"

namespace ildvs::dds {

std::string security_mode_line(const Settings& settings, bool loopback_only, Role role) {
  if (settings.security.enabled)
    return "DDS security on: identity " + std::string(role_name(role)) + ", set-up " + settings.security.dir;
  if (loopback_only) return "DDS security off: loopback only";
  if (!settings.security.allow_unsecured_network)
    throw std::runtime_error("DDS security is off and the Cyclone configuration '" + settings.cyclone_config +
                             "' reaches the network: refusing to start (set security.enabled, or "
                             "security.allow_unsecured_network to run unprotected)");
  return "WARNING: DDS security OFF on a networked configuration (" + settings.cyclone_config +
         "): anyone on the network can command the robot (security.allow_unsecured_network is set)";
}

void announce_security_mode(const Settings& settings, Role role) {
  const bool loopback = !settings.cyclone_config.empty() && is_loopback_only_config(settings.cyclone_config);
  const std::string line = security_mode_line(settings, loopback, role);
  static std::mutex mutex;
  static std::set<std::string> said;
  std::lock_guard lock(mutex);
  if (said.insert(line).second) std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace ildvs::dds
