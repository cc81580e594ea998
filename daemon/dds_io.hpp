// The DDS edge of ildvs-controld: one thread takes features and commands (screening features and validating
// commands before they reach the RT thread) and tracks the perception writer's liveliness; another publishes
// the status records the RT thread queues and logs every state transition and acknowledgement.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "channels.hpp"
#include "command/command.hpp"
#include "command/rate_limit.hpp"
#include "control/feature_screen.hpp"
#include "control/feature_source.hpp"
#include "dds/entity.hpp"
#include "io_thread.hpp"

namespace ildvs::controld {

class DdsInput {
 public:
  DdsInput(const dds::Participant& participant, Channels& channels, const control::FeatureLimits& limits,
           const command::ValidationLimits& command_limits, const command::RateLimit& command_rate);
  ~DdsInput();
  void start();
  void stop();

 private:
  void loop();
  void take_features();
  void take_commands();

  Channels& channels_;
  control::FeatureLimits limits_;
  command::ValidationLimits command_limits_;
  dds::Reader<msg::Features> features_;
  dds::Reader<msg::Command> commands_;
  dds::WaitSet waitset_;
  IoThread thread_;
  control::FeatureSourceArbiter source_;
  // The reason of the current run of rejected samples (accepted when there is none): the log says why once
  // per run, since status carries only the count.
  control::Verdict rejecting_ = control::Verdict::accepted;
  std::uint64_t run_rejected_ = 0;
  std::uint64_t commands_taken_ = 0;  // the arrival count of each command (command_lanes.hpp)
  command::CommandRateLimiter command_rate_;
  command::RateLimit command_rate_limit_;
  std::uint64_t run_rate_limited_ =
      0;  // commands dropped in the current run over the limit, logged once per run
  bool alive_ = false;
};

class StatusPublisher {
 public:
  // log: one line per transition or acknowledgement (stderr in the daemon).
  StatusPublisher(const dds::Participant& participant, Channels& channels,
                  std::function<void(const std::string&)> log);
  ~StatusPublisher();
  void start();
  // Publishes what is left in the ring, then stops.
  void stop();
  // "servoing, eta 12.3 px, ..." for systemd's STATUS=.
  std::string summary() const;

 private:
  void loop();
  void publish(const StatusSlot& s);

  Channels& channels_;
  std::function<void(const std::string&)> log_;
  dds::Writer<msg::Status> writer_;
  IoThread thread_;
  std::uint64_t seq_ = 0;
  std::uint64_t last_transition_ = 0;
  std::uint64_t last_ack_ = 0;
  std::uint32_t last_bus_faults_ = 0;
  bool last_outside_envelope_ = false;
  bool last_imitation_finished_ = false;
  mutable std::mutex summary_mutex_;
  std::string summary_;
  std::unique_ptr<msg::Status> wire_;
};

}  // namespace ildvs::controld
