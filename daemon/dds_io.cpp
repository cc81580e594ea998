#include "dds_io.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "bus/fault_names.hpp"
#include "command_lanes.hpp"
#include "wire.hpp"
#include "wire/features_wire.hpp"

namespace ildvs::controld {

using namespace std::chrono_literals;

DdsInput::DdsInput(const dds::Participant& participant, Channels& channels,
                   const control::FeatureLimits& limits, const command::ValidationLimits& command_limits,
                   const command::RateLimit& command_rate)
    : channels_(channels),
      limits_(limits),
      command_limits_(command_limits),
      // A reader history deeper than the topic's keep-last-1: when this thread is late, it still screens (and
      // counts) every sample that arrived; only the newest accepted one goes on to the RT thread.
      features_(participant, dds::with_history_depth(dds::features_qos(participant.qos_timings()), 16)),
      commands_(participant),
      waitset_(participant),
      // The source may change once it has been silent for the liveliness lease: when DDS would call it dead.
      source_(participant.qos_timings().features_lease_ns),
      command_rate_(command_rate),
      command_rate_limit_(command_rate) {
  waitset_.attach(features_.data_condition(), 1);
  waitset_.attach(commands_.data_condition(), 2);
  waitset_.attach(features_.handle(), 3);  // liveliness and deadline statuses
}

DdsInput::~DdsInput() {
  stop();
}

void DdsInput::start() {
  // Without inputs the loop must not keep servoing: perception counts as dead (a fault while servoing) and
  // the daemon shuts down through the gate.
  thread_.start(
      "DDS input thread", channels_, [this] { loop(); }, [this] { channels_.perception_alive.store(false); });
}

void DdsInput::stop() {
  thread_.request_stop();
  waitset_.wake();
  thread_.join();
}

void DdsInput::take_features() {
  msg::Features on_wire{};
  dds::SampleInfo info;
  while (features_.take(on_wire, &info)) {
    channels_.counters.features_received.fetch_add(1, std::memory_order_relaxed);
    const FeatureSample s = wire::features_from_wire(on_wire, info.received_mono_ns);
    const control::SourcedVerdict sv =
        control::screen_from_source(source_, s, info.writer, info.received_mono_ns, limits_);
    const control::Verdict v = sv.verdict;
    if (sv.new_source && source_.source_changes() > 0) {
      channels_.counters.features_source_changes.store(source_.source_changes(), std::memory_order_relaxed);
      std::fprintf(stderr,
                   "ildvs-controld: features from a new writer from sequence %llu on: the previous one fell "
                   "silent (a restarted perception)\n",
                   static_cast<unsigned long long>(s.seq));
    }
    if (sv.rebased) {
      std::fprintf(stderr,
                   "ildvs-controld: features sequence re-based at %llu: the source's samples were all "
                   "\"regressed\" for the liveliness lease (its count had jumped ahead)\n",
                   static_cast<unsigned long long>(s.seq));
    }
    channels_.counters.features_by_verdict[static_cast<std::size_t>(v)].fetch_add(1,
                                                                                  std::memory_order_relaxed);
    if (control::is_rejection(v)) {
      channels_.counters.features_rejected.fetch_add(1, std::memory_order_relaxed);
      if (v != rejecting_) {
        std::fprintf(stderr, "ildvs-controld: features rejected from sequence %llu on: %s\n",
                     static_cast<unsigned long long>(s.seq), std::string(control::to_string(v)).c_str());
        rejecting_ = v;
      }
      ++run_rejected_;
      continue;
    }
    if (!control::hands_over(v)) continue;  // a missed frame: the loop keeps the last measurement
    if (rejecting_ != control::Verdict::accepted) {
      std::fprintf(stderr, "ildvs-controld: features accepted again at sequence %llu after %llu rejected\n",
                   static_cast<unsigned long long>(s.seq), static_cast<unsigned long long>(run_rejected_));
      rejecting_ = control::Verdict::accepted;
      run_rejected_ = 0;
    }
    FeatureSlot& slot = channels_.features.back();
    slot.present = true;
    slot.sample = s;
    channels_.features.publish();
  }
}

void DdsInput::take_commands() {
  msg::Command wire{};
  while (commands_.take(wire)) {
    channels_.counters.commands_received.fetch_add(1, std::memory_order_relaxed);
    CommandSlot slot = command_from_wire(wire, ildvs::clock::realtime_ns(), command_limits_);
    if (!admit_command(command_rate_, slot, ildvs::clock::monotonic_ns())) {
      channels_.counters.commands_rate_limited.fetch_add(1, std::memory_order_relaxed);
      if (run_rate_limited_++ == 0) {
        std::fprintf(
            stderr,
            "ildvs-controld: commands over the rate limit (%.0f/s, burst %.0f): dropping all but stops\n",
            command_rate_limit_.per_s, command_rate_limit_.burst);
      }
      continue;
    }
    if (run_rate_limited_ > 0) {
      std::fprintf(stderr, "ildvs-controld: back under the command rate limit after dropping %llu\n",
                   static_cast<unsigned long long>(run_rate_limited_));
      run_rate_limited_ = 0;
    }
    if (slot.valid && slot.verb == command::Verb::stop && slot.stamp_out_of_range) {
      // Never a reason to refuse a stop (docs/design.md §5.5), but the operator's clock is worth a look.
      const double age_s = static_cast<double>(slot.age_ns) * 1e-9;
      std::fprintf(stderr,
                   "ildvs-controld: stop from '%s' stamped %.3f s %s (sender's clock is off): applied\n",
                   slot.sender.c_str(), std::abs(age_s), age_s < 0.0 ? "in the future" : "old");
    }
    enqueue_command(channels_, slot, ++commands_taken_);
  }
}

void DdsInput::loop() {
  while (!thread_.stop_requested()) {
    waitset_.wait(20ms);
    // The reader is attached for its liveliness and deadline statuses; left set, a status (a writer matched)
    // would wake the wait at once, every time: a busy loop at 100 % of a core while perception runs.
    features_.clear_status_changes();
    take_features();
    take_commands();
    // Liveliness from DDS itself (lease expiry or deletion of a features writer), and of the source itself:
    // another writer alive beside a dead source (a tool, a stray perception) is not the perception the
    // controller listens to. A dead source's writer is unmatched once its lease expires; a takeover by a new
    // source is seen by the controller through features_source_changes.
    const dds::LivelinessState l = features_.liveliness();
    alive_ = l.alive_writers > 0 && (source_.source() == 0 || features_.matches_writer(source_.source()));
    channels_.perception_alive.store(alive_, std::memory_order_relaxed);
    channels_.counters.feature_deadline_misses.store(features_.deadline_misses(), std::memory_order_relaxed);
  }
}

StatusPublisher::StatusPublisher(const dds::Participant& participant, Channels& channels,
                                 std::function<void(const std::string&)> log)
    : channels_(channels),
      log_(std::move(log)),
      writer_(participant),
      wire_(std::make_unique<msg::Status>()) {}

StatusPublisher::~StatusPublisher() {
  stop();
}

void StatusPublisher::start() {
  thread_.start("status thread", channels_, [this] { loop(); });
}

void StatusPublisher::stop() {
  thread_.request_stop();
  thread_.join();
}

std::string StatusPublisher::summary() const {
  std::lock_guard lock(summary_mutex_);
  return summary_;
}

void StatusPublisher::publish(const StatusSlot& s) {
  status_to_wire(s, channels_.counters, ++seq_, ildvs::clock::realtime_ns(), *wire_);
  writer_.write(*wire_);
  const auto& c = s.control;
  if (c.transition.count != last_transition_) {
    last_transition_ = c.transition.count;
    log_(std::string("state ") + wire_->state_reason);
  }
  if (s.ack.count != last_ack_) {
    last_ack_ = s.ack.count;
    log_("command " + std::string(s.ack.verb.view()) + " (request " + std::to_string(s.ack.request_id) +
         "): " + (s.ack.result == 1 ? "accepted: " : "rejected: ") + std::string(s.ack.reason.view()));
  }
  // Bus faults latch in the backend whatever the state (idle included), so they get their own line: the
  // moment one latched is what an integrator looks for in the journal.
  if (s.bus.faults != last_bus_faults_) {
    last_bus_faults_ = s.bus.faults;
    log_(s.bus.faults
             ? "bus fault: " + bus::fault_names(s.bus.faults) + " (" + std::to_string(s.bus.frames_sent) +
                   " frames sent, " + std::to_string(s.bus.frames_received) + " received)"
             : std::string("bus faults cleared"));
  }
  // The NODE's trust region and the end of its imitation change what moves the robot without a state
  // transition (under IL-DVS): each gets a line when it starts and ends.
  if (c.node_outside_envelope != last_outside_envelope_) {
    last_outside_envelope_ = c.node_outside_envelope;
    log_(c.node_outside_envelope ? "NODE belief left its envelope (" + std::string(c.envelope_detail.view()) +
                                       "): sigma fades out"
                                 : std::string("NODE belief back inside its envelope"));
  }
  if (c.imitation_finished != last_imitation_finished_) {
    last_imitation_finished_ = c.imitation_finished;
    if (c.imitation_finished)
      log_("NODE imitation finished (tau " + std::to_string(c.belief_phase) + "): sigma is zero");
  }
  char line[160];
  std::snprintf(line, sizeof line, "%s, eta %.1f px, overruns %llu%s",
                std::string(control::to_string(c.state)).c_str(), c.eta_px,
                static_cast<unsigned long long>(s.overruns), c.fault_bits ? ", FAULT" : "");
  std::lock_guard lock(summary_mutex_);
  summary_ = line;
}

void StatusPublisher::loop() {
  StatusSlot slot;
  for (;;) {
    bool any = false;
    while (channels_.status.try_pop(slot)) {
      publish(slot);
      any = true;
    }
    if (thread_.stop_requested() && !any) break;
    // The RT thread cannot wake anyone without a system call, so this non-RT thread polls: at 2 ms the added
    // status latency is far below the 10 ms status period.
    std::this_thread::sleep_for(2ms);
  }
}

}  // namespace ildvs::controld
