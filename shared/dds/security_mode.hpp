// The security mode a process runs in, decided from its settings and said once at start-up on stderr:
//   "DDS security on: identity controld, set-up /etc/ildvs/security"
//   "DDS security off: loopback only"
//   "WARNING: DDS security OFF on a networked configuration ..." (only with allow_unsecured_network)
// A networked configuration without security and without the override is refused (std::runtime_error).
#pragma once

#include <string>

#include "dds/security.hpp"
#include "dds/settings.hpp"

namespace ildvs::dds {

// Pure: the start-up line for these settings, given whether the Cyclone XML is loopback-only. Throws for the
// refused combination.
std::string security_mode_line(const Settings& settings, bool loopback_only, Role role);

// Prints security_mode_line to stderr, once per distinct line in this process (every participant asks).
void announce_security_mode(const Settings& settings, Role role);

}  // namespace ildvs::dds
