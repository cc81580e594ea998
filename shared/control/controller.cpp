#include "control/controller.hpp"

#include <algorithm>
#include <cmath>

#include "bus/fault_names.hpp"
#include "clock/clock.hpp"
#include "core/box_features.hpp"
#include "core/feature_transport.hpp"
#include "core/frames.hpp"
#include "core/so3.hpp"

namespace ildvs::control {
namespace {

bool pose_finite(const Pose& p) {
  return p.position.allFinite() && p.orientation.coeffs().allFinite();
}

double seconds(std::int64_t ns) {
  return static_cast<double>(ns) * 1e-9;
}

bool needs_sigma(Scheme s) {
  return s != Scheme::dvs;
}

// A reason's detail that sets a measurement against its limit: "feedback age 0.150 s > 0.100 s".
ReasonText against_limit(std::string_view what, double value, int value_digits, std::string_view relation,
                         double limit, int limit_digits, std::string_view unit) {
  ReasonText t;
  t.append(what).append(" ").append(value, value_digits).append(" ").append(unit);
  t.append(" ").append(relation).append(" ").append(limit, limit_digits).append(" ").append(unit);
  return t;
}

}  // namespace

Controller::Controller(const ControllerConfig& config, SigmaSource* sigma)
    : config_(config),
      sigma_(sigma),
      gate_(config.gate, config.period_s()),
      poses_(static_cast<std::size_t>(std::ceil(config.pose_history_s * config.rate_hz)) + 2),
      robot_poses_(
          static_cast<std::size_t>(std::ceil(4.0 * config.measured_speed_window_s * config.rate_hz)) + 4),
      timing_(config.timing) {
  status_.scheme = config.scheme.scheme;
  status_.split = config.scheme.split;
  status_.transition = {State::idle, State::idle, Reason::startup, {}, 0, 0};
}

bool Controller::at_rest() const {
  return (status_.state == State::idle || status_.state == State::fault) && gate_.at_rest() &&
         !robot_enabled_;
}

void Controller::transition(State to, Reason reason, std::string_view detail) {
  Transition& t = status_.transition;
  t.from = status_.state;
  t.to = to;
  t.reason = reason;
  t.detail.clear();
  t.detail.append(detail);
  t.stamp_ns = now_ns_;
  ++t.count;
  status_.state = to;
  converged_for_s_ = 0.0;
}

void Controller::latch_fault(Reason reason, std::string_view detail) {
  status_.fault_bits |= fault_bit_for(reason);
  if (status_.fault_reason.empty()) {
    status_.fault_reason.append(to_string(reason));
    if (!detail.empty()) status_.fault_reason.append(": ").append(detail);
  }
  if (status_.state != State::fault) transition(State::fault, reason, detail);
}

bool Controller::features_fresh() const {
  return features_present_ && features_.valid &&
         seconds(clock::elapsed_ns(now_ns_, features_.capture_mono_ns)) <= config_.feature_timeout_s;
}

Ack Controller::refuse(std::string_view why) const {
  Ack a;
  a.accepted = false;
  a.text.append(why);
  return a;
}

Ack Controller::accept(std::string_view what) const {
  Ack a;
  a.accepted = true;
  a.text.append(what);
  return a;
}

// --- commands ---

Ack Controller::arm() {
  if (status_.state != State::idle) {
    return refuse(status_.state == State::fault ? "in fault: reset first" : "not idle");
  }
  if (!gate_.at_rest()) return refuse("still decelerating");
  if (!have_feedback_ ||
      seconds(clock::elapsed_ns(now_ns_, feedback_.stamp_ns)) > config_.feedback_timeout_s) {
    return refuse("no fresh robot feedback");
  }
  if (bus_faults_ != bus::bus_fault_none) return refuse("robot bus reports a fault: reset first");
  if (!config_.gate.workspace.contains(feedback_.measured.position))
    return refuse("robot outside the workspace box");
  gate_.reset(feedback_.measured);
  transition(State::armed, Reason::arm_command);
  return accept("armed");
}

bool Controller::restart_sigma() {
  if (!needs_sigma(status_.scheme)) {
    sigma_restart_needed_ = false;
    return true;
  }
  if (sigma_ == nullptr) return false;
  const Box box = box_from_corners(features_.filtered_corners);
  const NodeFeatures f0 = node_features(box, static_cast<double>(config_.scheme.camera.width),
                                        static_cast<double>(config_.scheme.camera.height));
  if (!sigma_->reset(f0, feedback_.measured)) return false;  // still needed: resume stays refused
  sigma_restart_needed_ = false;
  return true;
}

Ack Controller::start() {
  const State s = status_.state;
  if (s == State::servoing) return refuse("already servoing");
  if (s != State::armed && s != State::hold && s != State::converged) {
    return refuse(s == State::fault ? "in fault: reset first" : "not armed: arm first");
  }
  if (!features_fresh())
    return refuse(features_present_ && !features_.valid ? "target lost" : "no fresh features");
  if (needs_sigma(status_.scheme) && sigma_ == nullptr)
    return refuse("scheme needs a NODE model and none is loaded");
  if (!restart_sigma()) return refuse("NODE integrator refused the measured start state");
  session_source_changes_ = source_changes_;
  transition(State::servoing, Reason::start_command);
  return accept("servoing");
}

// A stop is accepted in every state (docs/design.md §5.5): whoever sends it must learn that the robot is, or
// is being brought, to rest, never "refused". In idle and fault the robot is already decelerating or at rest,
// and a fault stays latched (only reset clears it).
Ack Controller::stop() {
  const State s = status_.state;
  if (s == State::fault) {
    return accept(gate_.at_rest() ? "in fault, at rest (reset clears the fault)"
                                  : "in fault, decelerating to rest (reset clears the fault)");
  }
  if (s == State::idle)
    return accept(gate_.at_rest() ? "already idle, at rest" : "idle, decelerating to rest");
  transition(State::idle, Reason::stop_command);
  return accept("stopping: decelerating to idle");
}

Ack Controller::reset() {
  const State s = status_.state;
  if (s != State::fault && s != State::idle) return refuse("reset only in fault or idle: stop first");
  status_.fault_bits = fault_none;
  status_.fault_reason.clear();
  bus_reset_pending_ = true;
  if (s == State::fault) {
    transition(State::idle, Reason::reset_command);
    return accept("fault cleared");
  }
  return accept("bus faults cleared");
}

// Outside servoing a new scheme or s* is taken, and the NODE starts again from the measured state before
// servoing resumes (by start or auto_resume): its belief was integrated for the old task, or not at all while
// DVS ran.
Ack Controller::set_scheme(Scheme scheme, std::optional<SigmaSplit> split) {
  if (status_.state == State::servoing) return refuse("not while servoing: stop first");
  if (needs_sigma(scheme) && sigma_ == nullptr) return refuse("scheme needs a NODE model and none is loaded");
  status_.scheme = scheme;
  if (split) status_.split = *split;
  sigma_restart_needed_ = true;
  return accept(status_.state == State::hold ? "scheme set: the NODE restarts when servoing resumes"
                                             : "scheme set");
}

Ack Controller::set_desired(const CornerFeatures& desired) {
  if (status_.state == State::servoing) return refuse("not while servoing: stop first");
  if (!desired.allFinite()) return refuse("desired features not finite");
  config_.desired = desired;
  sigma_restart_needed_ = true;
  return accept(status_.state == State::hold ? "desired features set: the NODE restarts when servoing resumes"
                                             : "desired features set");
}

void Controller::shutdown() {
  const State s = status_.state;
  if (s != State::idle && s != State::fault) transition(State::idle, Reason::shutdown);
}

// --- the cycle ---

// The loop's own timing first: after a stall every other watchdog sees the stall's consequences (old
// feedback, a robot that drifted), and the operator should read the cause.
bool Controller::timing_watchdog(const CycleInput& in) {
  const TimingVerdict v = timing_.record(now_ns_, in.late_ns, in.overrun);
  status_.overruns_in_window = timing_.overruns_in_window(now_ns_);
  const State s = status_.state;
  const bool active = s == State::armed || s == State::servoing || s == State::converged || s == State::hold;
  if (!active || v == TimingVerdict::ok) return false;
  ReasonText detail;
  if (v == TimingVerdict::late_cycle) {
    detail = against_limit("started", static_cast<double>(in.late_ns) * 1e-3, 0, "after its deadline >",
                           static_cast<double>(config_.timing.max_late_ns) * 1e-3, 0, "us");
    latch_fault(Reason::late_cycle, detail.view());
  } else {
    detail.append_int(status_.overruns_in_window)
        .append(" overruns within ")
        .append(static_cast<double>(config_.timing.window_ns) * 1e-9, 3)
        .append(" s (limit ")
        .append_int(config_.timing.overrun_count)
        .append(")");
    latch_fault(Reason::overrun_rate, detail.view());
  }
  return true;
}

// What the robot does, measured, against what it may do: its speed against the gate's velocity limits and its
// position against the workspace. Judged whenever the robot is enabled: a stop ramp is motion too.
bool Controller::motion_watchdogs() {
  if (!robot_enabled_ || !have_feedback_) return false;
  const auto window = static_cast<std::int64_t>(config_.measured_speed_window_s * 1e9);
  const auto received = measured_speed(poses_, feedback_.stamp_ns, feedback_.measured, window);
  const auto robot =
      measured_speed(robot_poses_, robot_time_ns(feedback_.sequence), feedback_.measured, window);
  if (received || robot) {
    // The slower of the two clocks' readings: a burst compresses the reception clock, a lost feedback the
    // robot's (where the bus does not count it); a real overspeed shows on both. Where one clock's window is
    // not filled yet (the robot's counter restarted), the other alone.
    const MeasuredSpeed none{INFINITY, INFINITY};
    const MeasuredSpeed& a = received ? *received : none;
    const MeasuredSpeed& b = robot ? *robot : none;
    const MeasuredSpeed speed{std::min(a.linear_m_s, b.linear_m_s),
                              std::min(a.angular_rad_s, b.angular_rad_s)};
    status_.measured_speed = speed;
    const double factor = 1.0 + config_.measured_speed_margin;
    const double linear_limit = factor * config_.gate.linear.velocity_norm;
    const double angular_limit = factor * config_.gate.angular.velocity_norm;
    if (speed.linear_m_s > linear_limit) {
      latch_fault(Reason::measured_overspeed,
                  against_limit("linear", speed.linear_m_s, 3, ">", linear_limit, 3, "m/s").view());
      return true;
    }
    if (speed.angular_rad_s > angular_limit) {
      latch_fault(Reason::measured_overspeed,
                  against_limit("angular", speed.angular_rad_s, 3, ">", angular_limit, 3, "rad/s").view());
      return true;
    }
  }
  const safety::Workspace& box = config_.gate.workspace;
  const Eigen::Vector3d& p = feedback_.measured.position;
  const Eigen::Vector3d outside = (box.min - p).cwiseMax(p - box.max).cwiseMax(0.0);
  if (outside.maxCoeff() > config_.workspace_fault_margin_m) {
    Eigen::Index axis = 0;
    outside.maxCoeff(&axis);
    ReasonText detail;
    detail.append(std::string_view("xyz").substr(static_cast<std::size_t>(axis), 1))
        .append(" ")
        .append(p[axis], 4)
        .append(" m is ")
        .append(outside[axis], 4)
        .append(" m outside [")
        .append(box.min[axis], 3)
        .append(", ")
        .append(box.max[axis], 3)
        .append("]");
    latch_fault(Reason::workspace_left, detail.view());
    return true;
  }
  return false;
}

void Controller::watchdogs(const CycleInput& in) {
  if (timing_watchdog(in)) return;
  const State s = status_.state;
  const bool active = s == State::armed || s == State::servoing || s == State::converged || s == State::hold;
  if (!active) {
    if (s == State::idle) motion_watchdogs();  // a stop ramp is motion too
    return;
  }
  ReasonText detail;
  if (in.feedback_new && !pose_finite(in.feedback.measured)) {
    latch_fault(Reason::non_finite, "robot feedback pose");
    return;
  }
  const double feedback_age =
      have_feedback_ ? seconds(clock::elapsed_ns(now_ns_, feedback_.stamp_ns)) : INFINITY;
  if (feedback_age > config_.feedback_timeout_s) {
    latch_fault(
        Reason::feedback_timeout,
        against_limit("feedback age", feedback_age, 3, ">", config_.feedback_timeout_s, 3, "s").view());
    return;
  }
  // Feedback read in this cycle may have been received after the cycle's start, never a period later: a
  // stamp further ahead is a clock the timeout above cannot judge.
  if (feedback_age < -config_.period_s()) {
    latch_fault(Reason::feedback_from_future,
                against_limit("feedback age", feedback_age, 4, "<", -config_.period_s(), 4, "s").view());
    return;
  }
  if (in.bus.faults != bus::bus_fault_none) {
    // Names, not bits, for the operator reading status; fault_name() does not allocate.
    for (std::uint32_t bit = 1; bit != 0; bit <<= 1) {
      if (in.bus.faults & bit) detail.append(detail.view().empty() ? "" : "|").append(bus::fault_name(bit));
    }
    latch_fault(Reason::bus_fault, detail.view());
    return;
  }
  // In hold too: a dead perception process ends the servoing session (it cannot resume by itself).
  if ((s == State::servoing || s == State::hold) && !in.perception_alive) {
    latch_fault(Reason::liveliness_lost, "features writer not alive");
    return;
  }
  if ((s == State::servoing || s == State::hold) && in.features_source_changes != session_source_changes_) {
    latch_fault(Reason::liveliness_lost,
                "features source changed: the writer the session started with fell silent");
    return;
  }
  if (motion_watchdogs()) return;
  const double tracking = (gate_.target().position - feedback_.measured.position).norm();
  if (tracking > config_.max_tracking_error_m) {
    latch_fault(Reason::tracking_error,
                against_limit("commanded vs measured", tracking, 4, ">", config_.max_tracking_error_m, 4, "m")
                    .view());
  }
}

CornerFeatures Controller::predicted_features() {
  status_.features_predicted = false;
  status_.prediction_s = 0.0;
  if (!config_.predict_features) return features_.filtered_corners;
  const std::int64_t reference = features_.filtered_or_capture_mono_ns();
  // Feedback comes once a period and may lag by up to its timeout: a reference newer than the newest pose is
  // the newest pose.
  const auto forward = static_cast<std::int64_t>(config_.feedback_timeout_s * 1e9);
  const auto then = poses_.at(reference, forward);
  if (!then) {
    ++status_.prediction_misses;
    return features_.filtered_corners;
  }
  const Pose& cam = config_.scheme.ee_T_cam;
  const Pose base_T_then = compose(*then, cam);
  const Pose now_T_then = compose(inverse(compose(feedback_.measured, cam)), base_T_then);
  // The features' depth as seen from where they were captured.
  const ResolvedDepth depth =
      resolve_depth(config_.scheme.depth, features_.filtered_corners, config_.scheme.camera, base_T_then);
  const TransportResult moved =
      depth.status == Status::ok
          ? transport_corners(features_.filtered_corners, now_T_then, config_.scheme.camera, depth.policy)
          : TransportResult{features_.filtered_corners, depth.status};
  if (moved.status != Status::ok) {
    ++status_.prediction_misses;
    return features_.filtered_corners;
  }
  status_.features_predicted = true;
  status_.prediction_s = seconds(feedback_.stamp_ns - reference);
  return moved.corners;
}

Twist Controller::belief_tracking(const Pose& belief, bool position) const {
  const Pose& target = gate_.target();
  Twist t = Twist::Zero();
  // base_R_belief = Exp(φ)·base_R_target: φ, in base axes, is the rotation still to go.
  t.tail<3>() =
      config_.belief_gain_per_s * rotation_vector(align_hemisphere(belief.orientation, target.orientation) *
                                                  target.orientation.conjugate());
  if (position) t.head<3>() = config_.belief_gain_per_s * (belief.position - target.position);
  return t;
}

Twist Controller::servo() {
  SchemeParams params = config_.scheme;
  params.scheme = status_.scheme;
  params.split = status_.split;
  SchemeInput si;
  si.features = uses_features() ? predicted_features() : features_.filtered_corners;
  si.raw_box = features_.raw_box;
  si.desired = config_.desired;
  si.base_R_ee = feedback_.measured.orientation;
  status_.belief_valid = false;
  if (needs_sigma(status_.scheme)) {
    const SigmaSample sigma = sigma_->step(config_.period_s());
    if (!sigma.ok || !sigma.sigma_base.allFinite()) {
      latch_fault(Reason::sigma_failed, {});
      return Twist::Zero();
    }
    status_.sigma_base = sigma.sigma_base;
    status_.belief = sigma.belief;
    status_.belief_state = sigma.belief_state;
    status_.belief_phase = sigma.phase;
    status_.belief_valid = true;
    status_.sigma_weight = sigma.weight;
    status_.node_outside_envelope = sigma.outside_envelope;
    status_.imitation_finished = sigma.finished;
    status_.envelope_detail.clear();
    status_.envelope_detail.append(sigma.envelope_detail.view());
    si.sigma_base = sigma.sigma_base;
    const bool node_orientation = status_.scheme == Scheme::iil || status_.split == SigmaSplit::paper;
    if (node_orientation) si.sigma_base += belief_tracking(sigma.belief, status_.scheme == Scheme::iil);
    if (status_.scheme == Scheme::ildvs && status_.split == SigmaSplit::paper)
      // Only the height: objects are moved on the table, which stays where it was, so the belief's height
      // above it is still the demonstrated one where its horizontal position (the old object place) is not.
      si.hidden_base.z() =
          config_.belief_position_gain_per_s * (sigma.belief.position.z() - gate_.target().position.z());
    if (status_.scheme == Scheme::iil) {
      // σ is all IIL has: leaving the envelope holds the robot, the end of the imitation is its convergence.
      if (sigma.outside_envelope) {
        transition(State::hold, Reason::node_envelope, sigma.envelope_detail.view());
        return Twist::Zero();
      }
      if (sigma.finished) {
        transition(State::converged, Reason::imitation_done);
        return Twist::Zero();
      }
    }
  } else {
    status_.sigma_base.setZero();
    status_.sigma_weight = 0.0;
  }
  if (uses_features()) {
    // A table-plane depth becomes this cycle's constant; a ray that misses the table (the camera looking up)
    // cannot see an object on it, so the law refuses like any other bad depth.
    const ResolvedDepth depth =
        resolve_depth(params.depth, si.features, params.camera, compose(feedback_.measured, params.ee_T_cam));
    if (depth.status != Status::ok) {
      latch_fault(Reason::law_failed, "table-plane depth: the ray through the box centre misses the table");
      return Twist::Zero();
    }
    params.depth = depth.policy;
  }
  const SchemeOutput out = compute_scheme(si, params);
  status_.eta_px = out.law.eta;
  status_.alpha = out.law.alpha;
  status_.branch = out.law.branch;
  status_.error = out.error;
  if (out.status != Status::ok) {
    latch_fault(out.status == Status::non_finite_input || out.status == Status::non_finite_output
                    ? Reason::non_finite
                    : Reason::law_failed,
                to_string(out.status));
    return Twist::Zero();
  }
  if (!uses_features()) {
    // IIL's η is informative only (the last features it saw, possibly old: the status' feature age says);
    // it never ends the run.
    return out.velocity_base;
  }
  // Converged means the whole task is done: the image error is small and, where the NODE drives, its
  // imitation has ended (τ past 1, σ faded out). Stopping earlier would freeze the demonstrated motion half
  // way, e.g. the orientation the NODE was still turning towards its goal.
  const bool imitation_over = !needs_sigma(status_.scheme) || status_.imitation_finished;
  if (out.law.eta < config_.converge_eta_px && imitation_over) {
    converged_for_s_ += config_.period_s();
    if (converged_for_s_ >= config_.converge_dwell_s) {
      transition(State::converged, Reason::converged,
                 against_limit("eta", out.law.eta, 3, "<", config_.converge_eta_px, 3, "px").view());
      return Twist::Zero();
    }
  } else {
    converged_for_s_ = 0.0;
  }
  return out.velocity_base;
}

CycleOutput Controller::step(const CycleInput& in) {
  now_ns_ = in.now_ns;
  ++status_.cycle;
  status_.stamp_ns = in.now_ns;
  if (in.feedback_new && pose_finite(in.feedback.measured)) {
    feedback_ = in.feedback;
    have_feedback_ = true;
    poses_.push(in.feedback.stamp_ns, in.feedback.measured);
    // A counter that went back (the robot restarted) starts the robot's clock afresh.
    if (in.feedback.sequence <= last_robot_sequence_) robot_poses_.clear();
    last_robot_sequence_ = in.feedback.sequence;
    robot_poses_.push(robot_time_ns(in.feedback.sequence), in.feedback.measured);
  }
  features_present_ = in.features_present;
  if (in.features_present) features_ = in.features;
  status_.perception_alive = in.perception_alive;
  source_changes_ = in.features_source_changes;
  bus_faults_ = in.bus.faults;

  watchdogs(in);

  // Feature-driven transitions of the servoing states.
  const bool fresh = features_fresh();
  if (status_.state == State::servoing && !fresh && uses_features()) {
    if (features_present_ && !features_.valid) {
      transition(State::hold, Reason::target_lost);
    } else {
      const double age =
          features_present_ ? seconds(clock::elapsed_ns(now_ns_, features_.capture_mono_ns)) : INFINITY;
      transition(State::hold, Reason::features_stale,
                 against_limit("feature age", age, 4, ">", config_.feature_timeout_s, 3, "s").view());
    }
  } else if (status_.state == State::hold && fresh && config_.auto_resume && uses_features() &&
             status_.transition.reason != Reason::node_envelope) {
    // The hold paused the imitation (the NODE is not stepped while holding); resuming continues it where it
    // stopped. Restarting it from the measured state would begin the demonstrated motion again from wherever
    // the robot stopped, once per brief perception stall. Unless the task changed meanwhile (set_scheme,
    // set_desired): then the NODE starts again from the measured state, and without a NODE that accepts it
    // the robot stays in hold.
    if (!sigma_restart_needed_ || restart_sigma()) transition(State::servoing, Reason::features_resumed);
  }

  Twist request = Twist::Zero();
  if (status_.state == State::servoing)
    request = servo();
  else if (fresh && features_.valid && config_.desired.allFinite())
    // Not servoing (armed, hold, converged): η is still the image error the operator and the evaluation read,
    // not the last servoing cycle's value (or zero when there was none); predicted to the present as while
    // servoing, so it does not jump by the filter's lag when the robot stops.
    status_.eta_px = (predicted_features() - config_.desired).norm();
  status_.twist_requested = request;

  CycleOutput out;
  const State s = status_.state;
  if ((s == State::idle || s == State::fault) && gate_.at_rest()) {
    // At rest and not driving: the robot is disabled and the gate's target follows the measured pose, so the
    // next arm starts from where the robot really is.
    if (have_feedback_) gate_.reset(feedback_.measured);
    robot_enabled_ = false;
    status_.acceleration_cmd.setZero();
    status_.gate_flags = 0;
    status_.gate_scale = 1.0;
  } else {
    const safety::GateOutput g = gate_.step(request);
    status_.acceleration_cmd = g.acceleration_base;
    status_.gate_flags = g.flags;
    status_.gate_scale = g.scale;
    if (s == State::servoing && g.flags != safety::gate_none) ++status_.gate_interventions;
    robot_enabled_ = true;
    if (g.fault()) latch_fault(Reason::non_finite, "requested twist");
  }

  out.command.sequence = ++command_sequence_;
  out.command.stamp_ns = in.now_ns;
  out.command.target = gate_.target();
  out.command.velocity_base = robot_enabled_ ? gate_.velocity() : Twist::Zero();
  out.command.enabled = robot_enabled_;
  out.bus_reset = bus_reset_pending_;
  bus_reset_pending_ = false;

  status_.twist_cmd = out.command.velocity_base;
  status_.commanded = gate_.target();
  status_.measured = feedback_.measured;
  status_.feature_age_s =
      features_present_ ? seconds(clock::elapsed_ns(now_ns_, features_.capture_mono_ns)) : -1.0;
  status_.features_valid = features_present_ && features_.valid;
  status_.feedback_age_s = have_feedback_ ? seconds(clock::elapsed_ns(now_ns_, feedback_.stamp_ns)) : -1.0;
  status_.last_feature_seq = features_present_ ? features_.seq : 0;
  ++status_.robot_commands_sent;
  return out;
}

}  // namespace ildvs::control
