// The time source of the bus engines: ildvs::clock::monotonic_ns by default; tests pass their own ClockFn to
// drive timeouts.
#pragma once

#include "clock/clock.hpp"

namespace ildvs::bus {

using ildvs::clock::ClockFn;

}  // namespace ildvs::bus
