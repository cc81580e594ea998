#include "wire.hpp"

#include <algorithm>

#include "wire/status_codes.hpp"

namespace ildvs::controld {
namespace {

void pose_to(const Pose& p, double (&out)[7]) {
  out[0] = p.position.x();
  out[1] = p.position.y();
  out[2] = p.position.z();
  out[3] = p.orientation.w();
  out[4] = p.orientation.x();
  out[5] = p.orientation.y();
  out[6] = p.orientation.z();
}

template <int N>
void vector_to(const Eigen::Matrix<double, N, 1>& v, double (&out)[N]) {
  for (int i = 0; i < N; ++i)
    out[i] = v[i];
}

void timing_to(const Percentiles& p, msg::TimingStats& out) {
  out.p50_us = p.p50_us;
  out.p99_us = p.p99_us;
  out.max_us = p.max_us;
}

}  // namespace

CommandSlot command_from_wire(const msg::Command& w, std::int64_t realtime_now_ns,
                              const command::ValidationLimits& limits) {
  CommandSlot slot;
  slot.request_id = w.request_id;
  slot.seq = w.seq;
  slot.verb_text.append(msg::text(w.verb));
  slot.sender.append(msg::text(w.sender));
  command::CommandText text;
  text.request_id = w.request_id;
  text.seq = w.seq;
  text.stamp_ns = w.stamp_ns;
  text.verb = msg::text(w.verb);
  text.args = msg::text(w.args);
  const command::ValidationResult r = command::validate_command(text, realtime_now_ns, limits);
  if (r.ok()) {
    slot.valid = true;
    slot.verb = r.command->verb;
    slot.command = r.command->command;
    slot.age_ns = r.command->age_ns;
    slot.stamp_out_of_range = r.command->stamp_out_of_range;
  } else {
    slot.error.append(r.error);
  }
  return slot;
}

void status_to_wire(const StatusSlot& slot, const InputCounters& counters, std::uint64_t seq,
                    std::int64_t realtime_now_ns, msg::Status& out) {
  const control::ControlStatus& c = slot.control;
  out = msg::Status{};
  out.seq = seq;
  out.stamp_ns = realtime_now_ns;
  out.state = wire::state_to_wire(c.state);
  control::ReasonText reason;
  reason.append(control::to_string(c.transition.from))
      .append(" -> ")
      .append(control::to_string(c.transition.to));
  reason.append(": ").append(control::to_string(c.transition.reason));
  if (!c.transition.detail.empty()) reason.append(" (").append(c.transition.detail.view()).append(")");
  msg::set_text_truncated(out.state_reason, reason.view());
  out.scheme = wire::scheme_to_wire(c.scheme);
  out.sigma_split = wire::split_to_wire(c.split);
  out.fault_bits = c.fault_bits;
  msg::set_text_truncated(out.fault_reason, c.fault_reason.view());
  out.eta_px = c.eta_px;
  out.alpha = c.alpha;
  vector_to<8>(c.error, out.error_px);
  vector_to<6>(c.twist_cmd, out.twist_cmd);
  vector_to<6>(c.acceleration_cmd, out.accel_cmd);
  vector_to<6>(c.sigma_base, out.sigma);
  pose_to(c.measured, out.pose_measured);
  pose_to(c.commanded, out.pose_commanded);
  vector_to<10>(c.belief_state, out.node_belief);
  out.node_tau = c.belief_phase;
  out.node_weight = c.sigma_weight;
  out.node_outside_envelope = c.node_outside_envelope;
  out.node_finished = c.imitation_finished;
  msg::set_text_truncated(out.node_envelope_detail, c.envelope_detail.view());
  out.features_predicted = c.features_predicted;
  out.prediction_s = c.prediction_s;
  out.prediction_misses = c.prediction_misses;
  out.gate_flags = c.gate_flags;
  out.gate_interventions = c.gate_interventions;
  timing_to(slot.period, out.period);
  timing_to(slot.compute, out.compute);
  out.overruns = slot.overruns;
  out.feature_age_s = c.feature_age_s;
  out.features_valid = c.features_valid;
  out.robot_feedback_age_s = c.feedback_age_s;
  out.measured_speed[0] = c.measured_speed.linear_m_s;
  out.measured_speed[1] = c.measured_speed.angular_rad_s;
  out.overruns_in_window = c.overruns_in_window;
  out.perception_alive = c.perception_alive;
  out.feature_deadline_misses = counters.feature_deadline_misses.load(std::memory_order_relaxed);
  out.features_received = counters.features_received.load(std::memory_order_relaxed);
  out.features_rejected = counters.features_rejected.load(std::memory_order_relaxed);
  out.features_second_writer =
      counters.features_by_verdict[static_cast<std::size_t>(control::Verdict::second_writer)].load(
          std::memory_order_relaxed);
  out.features_source_changes = counters.features_source_changes.load(std::memory_order_relaxed);
  out.commands_received = counters.commands_received.load(std::memory_order_relaxed);
  out.commands_rejected = counters.commands_rejected.load(std::memory_order_relaxed);
  out.command_ring_drops = counters.command_ring_drops.load(std::memory_order_relaxed);
  out.commands_rate_limited = counters.commands_rate_limited.load(std::memory_order_relaxed);
  out.robot_commands_sent = c.robot_commands_sent;
  out.bus_errors = slot.bus.errors;
  out.last_feature_seq = c.last_feature_seq;
  out.last_command_seq = slot.ack.command_seq;
  out.ack_request_id = slot.ack.request_id;
  out.ack_result = slot.ack.result;
  msg::set_text_truncated(out.ack_verb, slot.ack.verb.view());
  msg::set_text_truncated(out.ack_reason, slot.ack.reason.view());
  msg::set_text_truncated(out.command_holder, slot.command_holder.view());
}

}  // namespace ildvs::controld
