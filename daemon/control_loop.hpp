// The body of the RT thread: one cycle gathers the inputs (latest features, pending commands, robot
// feedback), runs the controller, sends the command, accounts timing and queues status. cycle() is separate
// from the sleeping loop so tests can run it 10⁵ times and count allocations (there must be none).
#pragma once

#include <cstdint>
#include <string_view>

#include "bus/robot_bus.hpp"
#include "channels.hpp"
#include "command/authority.hpp"
#include "control/controller.hpp"
#include "rt/periodic_wakeup.hpp"

namespace ildvs::controld {

using rt::PeriodicWakeup;
using rt::Tick;

class ControlLoop {
 public:
  // status_every: cycles between routine status records (transitions and acknowledgements go out at once).
  ControlLoop(const control::ControllerConfig& config, control::SigmaSource* sigma, bus::RobotBus& bus,
              Channels& channels, std::uint32_t status_every);

  // One cycle started at `tick`. Returns false once a requested shutdown has brought the robot to rest.
  bool cycle(const Tick& tick) noexcept;

  // Cycles until shutdown completes (or `max_shutdown_s` after it was requested, whichever first).
  void run(PeriodicWakeup& wakeup, double max_shutdown_s) noexcept;

  const LoopStats& stats() const { return stats_; }
  const control::Controller& controller() const { return controller_; }
  std::uint64_t overruns() const { return overruns_; }

 private:
  void apply(const CommandSlot& c) noexcept;
  void supersede(const CommandSlot& c) noexcept;  // rejected: a later stop was applied first
  void reject(const CommandSlot& c, std::string_view reason) noexcept;
  void push_status() noexcept;

  control::Controller controller_;
  bus::RobotBus& bus_;
  Channels& channels_;
  std::uint32_t status_every_;
  LoopStats stats_;
  FeatureSlot features_;
  AckRecord ack_;
  command::CommandAuthority authority_;  // one operator at a time (docs/design.md §5.5)
  std::uint64_t cycles_ = 0;
  std::uint64_t overruns_ = 0;
  std::int64_t last_start_ns_ = 0;
  std::int64_t window_start_ns_ = 0;
  std::uint64_t last_transition_ = ~0ull;
  std::uint64_t last_ack_ = 0;
  std::uint64_t last_stop_arrival_ = 0;  // arrival count of the last stop applied
  bool shutdown_started_ = false;
  std::uint64_t status_drops_ = 0;
};

}  // namespace ildvs::controld
