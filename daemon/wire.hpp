// Conversions between the DDS wire types (shared/dds, generated from the IDL) and the daemon's channel slots
// for commands and status. Pure: no DDS calls, no clock; the DDS threads pass the time in. Features samples
// and the status codes convert in shared/wire.
#pragma once

#include <cstdint>

#include "channels.hpp"
#include "command/command.hpp"
#include "dds/msgs.hpp"

namespace ildvs::controld {

// Validates the command text (verb, arguments, age) with the shared rules; an invalid one becomes a rejected
// slot.
CommandSlot command_from_wire(const msg::Command& wire, std::int64_t realtime_now_ns,
                              const command::ValidationLimits& limits);

// Fills a Status_ sample; `seq` is the publisher's sequence number, `realtime_now_ns` its source stamp.
void status_to_wire(const StatusSlot& slot, const InputCounters& counters, std::uint64_t seq,
                    std::int64_t realtime_now_ns, msg::Status& out);

}  // namespace ildvs::controld
