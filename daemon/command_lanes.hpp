// Which lane a received command takes to the RT thread, and what the RT thread does with what it finds there.
// A stop must act within one cycle of arriving however many other commands are queued (a storm of them filled
// the 64-slot ring 1670 times over in `ildvs fault run --only command_storm_then_stop`), so valid stops
// travel in a lane of their own, drained first. A stop overtakes only what came before it: those queued
// commands are rejected as superseded (a `start` sent just before a `stop` must not restart the robot after
// it), and what comes after the stop is applied as usual.
#pragma once

#include <cstdint>

#include "channels.hpp"
#include "command/rate_limit.hpp"

namespace ildvs::controld {

// DDS thread: stamps the slot with its arrival count and pushes it into its lane. False when the lane was
// full (counted in command_ring_drops); a stop is then lost only if eight stops are already waiting.
bool enqueue_command(Channels& channels, CommandSlot slot, std::uint64_t arrival) noexcept;

// DDS thread, before enqueue_command: everything but a valid stop counts against the rate limit (a flood of
// commands, valid or not, is dropped before it reaches the ring; the stop lane never is). `now_ns` monotonic.
bool admit_command(command::CommandRateLimiter& limiter, const CommandSlot& slot,
                   std::int64_t now_ns) noexcept;

// RT thread: true when `slot` (from the ordinary ring) arrived before a stop already applied, whose arrival
// count is `last_stop_arrival`; its acknowledgement then says so.
constexpr bool superseded_by_stop(const CommandSlot& slot, std::uint64_t last_stop_arrival) noexcept {
  return slot.arrival < last_stop_arrival;
}

}  // namespace ildvs::controld
