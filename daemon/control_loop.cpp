#include "control_loop.hpp"

#include <algorithm>
#include <variant>

#include "command_lanes.hpp"

namespace ildvs::controld {
namespace {

template <class... Ts>
struct overloaded : Ts... {
  using Ts::operator()...;
};
template <class... Ts>
overloaded(Ts...) -> overloaded<Ts...>;

constexpr std::int64_t window_ns = 1'000'000'000;
constexpr int max_commands_per_cycle = 4;

}  // namespace

ControlLoop::ControlLoop(const control::ControllerConfig& config, control::SigmaSource* sigma,
                         bus::RobotBus& bus, Channels& channels, std::uint32_t status_every)
    : controller_(config, sigma),
      bus_(bus),
      channels_(channels),
      status_every_(status_every == 0 ? 1 : status_every) {}

void ControlLoop::reject(const CommandSlot& c, std::string_view reason) noexcept {
  ack_.request_id = c.request_id;
  ack_.command_seq = c.seq;
  ack_.verb = c.verb_text;
  ++ack_.count;
  ack_.result = 2;
  ack_.reason.clear();
  ack_.reason.append(reason);
  channels_.counters.commands_rejected.fetch_add(1, std::memory_order_relaxed);
}

void ControlLoop::apply(const CommandSlot& c) noexcept {
  if (!c.valid) return reject(c, c.error.view());
  switch (authority_.check(c.verb, c.sender.view())) {
    case command::AuthorityVerdict::allowed:
      break;
    case command::AuthorityVerdict::no_sender:
      return reject(c, "no sender: only a stop is taken from an unnamed operator");
    case command::AuthorityVerdict::other_holder: {
      control::ReasonText reason("'");
      reason.append(authority_.holder())
          .append("' holds the controller: only a stop from others (it releases it)");
      return reject(c, reason.view());
    }
  }
  ack_.request_id = c.request_id;
  ack_.command_seq = c.seq;
  ack_.verb = c.verb_text;
  ++ack_.count;
  const control::Ack a =
      std::visit(overloaded{
                     [&](const command::Arm&) { return controller_.arm(); },
                     [&](const command::Start&) { return controller_.start(); },
                     [&](const command::Stop&) { return controller_.stop(); },
                     [&](const command::Reset&) { return controller_.reset(); },
                     [&](const command::SetScheme& s) { return controller_.set_scheme(s.scheme, s.split); },
                     [&](const command::SetDesired& s) { return controller_.set_desired(s.corners); },
                     [&](const command::SetTarget&) {
                       // The tracked class is chosen by the detector; the controller servos on whatever box
                       // it is sent.
                       control::Ack ack;
                       ack.accepted = true;
                       ack.text.append("noted: the target class is selected by ildvs-perception");
                       return ack;
                     },
                 },
                 c.command);
  ack_.result = a.accepted ? 1 : 2;
  ack_.reason = a.text;
  if (c.stamp_out_of_range) {
    // Only a stop gets here with such a stamp: applied, and the acknowledgement says how far off it was.
    const double age_s = static_cast<double>(c.age_ns) * 1e-9;
    ack_.reason.append(" (stamped ")
        .append(age_s < 0.0 ? -age_s : age_s, 3)
        .append(age_s < 0.0 ? " s in the future)" : " s old)");
  }
  if (!a.accepted) channels_.counters.commands_rejected.fetch_add(1, std::memory_order_relaxed);
  authority_.applied(c.verb, c.sender.view(), a.accepted);
}

void ControlLoop::supersede(const CommandSlot& c) noexcept {
  reject(c, "superseded by a stop that arrived after it: not applied");
}

void ControlLoop::push_status() noexcept {
  StatusSlot s;
  s.control = controller_.status();
  s.ack = ack_;
  s.period = stats_.period.last_window();
  s.compute = stats_.step.last_window();
  s.overruns = overruns_;
  s.bus = bus_.health();
  s.status_drops = status_drops_;
  s.shutting_down = shutdown_started_;
  s.command_holder = authority_.holder();
  if (!channels_.status.try_push(s)) ++status_drops_;
  last_transition_ = s.control.transition.count;
  last_ack_ = ack_.count;
}

bool ControlLoop::cycle(const Tick& tick) noexcept {
  const std::int64_t t0 = tick.now_ns;
  stats_.latency.record(tick.late_ns);
  if (last_start_ns_ != 0) stats_.period.record(t0 - last_start_ns_);
  last_start_ns_ = t0;
  if (window_start_ns_ == 0) window_start_ns_ = t0;
  if (tick.overrun) ++overruns_;

  if (!shutdown_started_ && channels_.shutdown_requested.load(std::memory_order_relaxed)) {
    controller_.shutdown();
    shutdown_started_ = true;
  }
  // Each command's acknowledgement leaves in a status record of its own: status carries one ack, and with
  // several commands in one cycle all but the last would be lost.
  // Stops first, all of them, whatever else is queued (command_lanes.hpp).
  CommandSlot command;
  while (channels_.stops.try_pop(command)) {
    last_stop_arrival_ = std::max(last_stop_arrival_, command.arrival);
    apply(command);
    push_status();
  }
  for (int i = 0; i < max_commands_per_cycle && channels_.commands.try_pop(command); ++i) {
    if (superseded_by_stop(command, last_stop_arrival_)) {
      supersede(command);
    } else {
      apply(command);
    }
    push_status();
  }
  if (channels_.features.update()) features_ = channels_.features.front();

  control::CycleInput in;
  in.now_ns = t0;
  in.features_present = features_.present;
  in.features = features_.sample;
  in.perception_alive = channels_.perception_alive.load(std::memory_order_relaxed);
  in.features_source_changes = channels_.counters.features_source_changes.load(std::memory_order_relaxed);
  in.feedback_new = bus_.poll(in.feedback);
  in.bus = bus_.health();
  in.late_ns = tick.late_ns;
  in.overrun = tick.overrun;

  const std::int64_t s0 = clock::monotonic_ns();
  const control::CycleOutput out = controller_.step(in);
  const std::int64_t step_ns = clock::monotonic_ns() - s0;
  stats_.step.record(step_ns);
  if (controller_.state() == control::State::servoing) stats_.servo_step.record(step_ns);
  bus_.send(out.command);
  if (out.bus_reset) bus_.reset();

  if (t0 - window_start_ns_ >= window_ns) {
    stats_.latency.roll();
    stats_.period.roll();
    stats_.step.roll();
    stats_.servo_step.roll();
    stats_.cycle.roll();
    window_start_ns_ = t0;
  }
  ++cycles_;
  channels_.heartbeat.store(cycles_, std::memory_order_release);
  const auto& st = controller_.status();
  if (cycles_ % status_every_ == 0 || st.transition.count != last_transition_ || ack_.count != last_ack_) {
    push_status();
  }
  stats_.cycle.record(clock::monotonic_ns() - t0);
  return !(shutdown_started_ && controller_.at_rest());
}

void ControlLoop::run(PeriodicWakeup& wakeup, double max_shutdown_s) noexcept {
  std::int64_t give_up_ns = 0;
  for (;;) {
    const Tick t = wakeup.wait();
    if (!cycle(t)) break;
    if (shutdown_started_) {
      if (give_up_ns == 0) give_up_ns = t.now_ns + static_cast<std::int64_t>(max_shutdown_s * 1e9);
      if (t.now_ns > give_up_ns) break;
    }
  }
  push_status();  // the final state, at rest
  channels_.rt_finished.store(true, std::memory_order_release);
}

}  // namespace ildvs::controld
