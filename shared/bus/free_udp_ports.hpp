// Two UDP ports on 127.0.0.1 that the kernel says are free now, for runs and tests that start a controller
// and a robot side by side: fixed ports collide between parallel runs and with the ephemeral ports DDS binds.
#pragma once

#include <cstdint>
#include <utility>

namespace ildvs::bus {

// Both ports are bound to port 0 together (so they differ) and released. Another process could take one in
// between; the transport's bind then fails naming the port. Throws std::runtime_error when no socket opens.
std::pair<std::uint16_t, std::uint16_t> free_loopback_udp_ports();

}  // namespace ildvs::bus
