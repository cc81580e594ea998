// Whether a Cyclone DDS XML keeps DDS on this host. This is the one fact the security modes rest on
// (docs/dds.md, "Security"): unsecured DDS is allowed only where nothing leaves the loopback interface.
#pragma once

#include <string>

namespace ildvs::dds {

// True when the XML (comments ignored) names at least one network interface and every one of them is the
// loopback (name "lo", or an address in 127.0.0.0/8) and every unicast peer is a loopback address or
// "localhost" (multicast on lo stays on the host). Anything else (no interface: Cyclone would choose one;
// eth0; a remote peer) is networked. Pure: works on the XML text.
bool is_loopback_only_xml(const std::string& xml_text);

// Reads the file; throws std::runtime_error naming it when it cannot be read.
bool is_loopback_only_config(const std::string& xml_path);

}  // namespace ildvs::dds
