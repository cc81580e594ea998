// What crosses threads in ildvs-controld, and nothing else: features and commands in (DDS thread → RT
// thread), status out (RT thread → status publisher), plus a few atomics. All wait-free; nothing the RT
// thread touches allocates or locks.
#pragma once

#include <atomic>
#include <cstdint>

#include "bus/robot_bus.hpp"
#include "command/command.hpp"
#include "control/controller.hpp"
#include "ipc/spsc_ring.hpp"
#include "ipc/triple_buffer.hpp"
#include "loop_stats.hpp"

namespace ildvs::controld {

// The newest accepted features sample (latest value wins: a triple buffer).
struct FeatureSlot {
  bool present = false;
  FeatureSample sample;
};

// One received command, validated by the DDS thread (command::validate_command) or rejected with the reason.
// Commands are events, so they travel through a ring: none is lost or applied twice.
struct CommandSlot {
  std::uint64_t request_id = 0;
  std::uint64_t seq = 0;
  bool valid = false;
  command::Verb verb = command::Verb::arm;
  command::Command command;
  control::FixedText<32> verb_text;  // as received, for the acknowledgement
  control::ReasonText error;         // why it was rejected
  control::FixedText<64> sender;     // the operator who sent it (Command_.sender): one at a time
  std::uint64_t arrival = 0;         // the DDS thread's count of commands taken: the order they came in
  std::int64_t age_ns = 0;           // receiver's CLOCK_REALTIME − the sender's stamp (negative: ahead)
  bool stamp_out_of_range = false;   // only a stop is applied with such a stamp (its age is reported)
};

// The acknowledgement of the last command, as status reports it.
struct AckRecord {
  std::uint64_t request_id = 0;
  std::uint64_t command_seq = 0;
  std::uint8_t result = 0;  // 0 none, 1 accepted, 2 rejected (Status_ ACK_*)
  control::FixedText<32> verb;
  control::ReasonText reason;
  std::uint64_t count = 0;  // acknowledgements since start
};

// Counters the DDS thread keeps and status reports.
struct InputCounters {
  std::atomic<std::uint64_t> features_received{0};
  std::atomic<std::uint64_t> features_rejected{0};
  std::atomic<std::uint64_t> features_source_changes{0};  // a new writer took over from a silent one
  std::array<std::atomic<std::uint64_t>, control::verdict_count> features_by_verdict{};
  std::atomic<std::uint64_t> commands_received{0};
  std::atomic<std::uint64_t> commands_rejected{0};
  std::atomic<std::uint64_t> feature_deadline_misses{0};
  std::atomic<std::uint64_t> command_ring_drops{0};
  std::atomic<std::uint64_t> commands_rate_limited{0};  // over command::RateLimit, dropped before the ring
};

// One status record: what the controller reported plus the shell's loop figures.
struct StatusSlot {
  control::ControlStatus control;
  AckRecord ack;
  Percentiles period;
  Percentiles compute;  // the controller step: law + NODE + gate
  std::uint64_t overruns = 0;
  bus::BusHealth bus;
  std::uint64_t status_drops = 0;
  bool shutting_down = false;
  control::FixedText<64> command_holder;  // who holds the command authority; empty: nobody
};

struct Channels {
  ipc::TripleBuffer<FeatureSlot> features;
  ipc::SpscRing<CommandSlot, 64> commands;
  // Valid stops only, in a lane of their own that the RT thread drains first every cycle: a stop is never
  // queued behind other commands or dropped because they filled the ring. Commands that came before a stop
  // and are still queued are rejected as superseded by it (command_lanes.hpp).
  ipc::SpscRing<CommandSlot, 8> stops;
  ipc::SpscRing<StatusSlot, 256> status;
  InputCounters counters;
  std::atomic<bool> perception_alive{false};
  std::atomic<std::uint64_t> heartbeat{0};      // RT cycles completed: the supervisor watches it advance
  std::atomic<bool> shutdown_requested{false};  // SIGTERM/SIGINT
  std::atomic<bool> rt_finished{false};
  std::atomic<bool> io_failed{false};  // a DDS thread hit an error it cannot recover from: shut down, exit 1
};

}  // namespace ildvs::controld
