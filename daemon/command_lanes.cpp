#include "command_lanes.hpp"

namespace ildvs::controld {

bool enqueue_command(Channels& channels, CommandSlot slot, std::uint64_t arrival) noexcept {
  slot.arrival = arrival;
  const bool stop = slot.valid && slot.verb == command::Verb::stop;
  const bool queued = stop ? channels.stops.try_push(slot) : channels.commands.try_push(slot);
  if (!queued) channels.counters.command_ring_drops.fetch_add(1, std::memory_order_relaxed);
  return queued;
}

bool admit_command(command::CommandRateLimiter& limiter, const CommandSlot& slot,
                   std::int64_t now_ns) noexcept {
  if (slot.valid && slot.verb == command::Verb::stop) return true;
  return limiter.admit(now_ns);
}

}  // namespace ildvs::controld
