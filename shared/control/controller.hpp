// The per-cycle controller of ildvs-controld as a pure object: inputs of one cycle (clock, latest features,
// robot feedback, bus health, overrun streak) in, the robot command and the status of the cycle out. It holds
// the state machine (docs/design.md §5) and the one safety gate; the daemon shell only moves data between
// threads and the bus.
//
//   idle ──arm──> armed ──start──> servoing ──η < threshold for dwell, imitation over──> converged
//                   ^                 │ features stale / target lost          │  (IIL: imitation done)
//                   │                 v                                       │
//                   └──start──────  hold ──(auto_resume and fresh)──> servoing │
//   any active state ──watchdog──> fault (latched) ──reset──> idle;  stop: any active state ──> idle
//
// Every state that does not servo commands a zero twist through the gate, so stopping always respects the
// acceleration and jerk limits; idle and fault disable the robot only once the gate is at rest.
//
// The schemes (docs/design.md §3.4): DVS and IL-DVS servo on the features and hold when they go stale; IIL is
// the NODE's motion alone, open loop, so after its start (which needs features for the NODE's initial state)
// it neither uses features nor holds for them, and holds instead when the NODE's belief leaves the
// demonstrations' envelope (σ is all it has). Where the orientation is the NODE's (IL-DVS with the paper
// split, and IIL), the commanded orientation tracks the NODE's integrated belief, as the authors command the
// belief's orientation rather than add an angular velocity to the measured pose: it follows the belief to its
// goal and cannot drift by integration. IIL tracks the belief's position too.
//
// Features are predicted to the present before the law uses them: the perception pipeline's moving average
// describes the object as seen at the window's mean capture time, and the camera has moved since; the
// controller keeps the measured poses of the last seconds and carries the corners through that motion
// (core/feature_transport.hpp), so the 50-frame filter's lag does not stall the primary task.
//
// RT-safe: step() and the command methods allocate nothing, lock nothing and do no I/O.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>

#include "bus/robot_bus.hpp"
#include "control/feature_screen.hpp"
#include "control/fixed_text.hpp"
#include "control/measured_motion.hpp"
#include "control/pose_history.hpp"
#include "control/sigma_source.hpp"
#include "control/state.hpp"
#include "control/timing_watch.hpp"
#include "core/schemes.hpp"
#include "safety/safety_gate.hpp"

namespace ildvs::control {

struct ControllerConfig {
  double rate_hz = 1000.0;
  SchemeParams scheme;                              // scheme, split, law, camera, depth, hand-eye
  CornerFeatures desired = CornerFeatures::Zero();  // s*, pixels
  double feature_timeout_s = 0.1;                   // older features: hold
  double converge_eta_px = 2.0;                     // η below this ...
  double converge_dwell_s = 0.5;                    // ... for this long: converged
  bool auto_resume = false;                         // hold → servoing when features are fresh again
  double hold_decel_s = 0.5;           // the gate must stop within this (checked against its limits)
  double feedback_timeout_s = 0.02;    // robot feedback older than this: fault
  TimingLimits timing;                 // a late cycle, or too many overruns in a window: fault
  double max_tracking_error_m = 0.05;  // commanded vs measured position: fault beyond this
  // The measured motion against the gate's velocity limits: the mean speed over this window above
  // (1 + margin) times the limit is a fault (measured_motion.hpp).
  double measured_speed_window_s = 0.05;
  double measured_speed_margin = 0.2;
  // The measured position further than this outside the workspace box: fault (the gate keeps the target
  // inside; the robot lagging or overshooting it by more is not the gate's to fix).
  double workspace_fault_margin_m = 0.01;
  // Move the features with the camera's measured motion since the time they describe
  // (filtered_capture_mono_ns).
  bool predict_features = true;
  double pose_history_s = 8.0;  // how far back the measured poses are kept for that
  // Where the orientation is the NODE's: the commanded orientation (IIL: pose) is pulled towards the belief's
  // at this rate, on top of σ's own velocity, which already carries it along.
  double belief_gain_per_s = 5.0;
  // IL-DVS, paper split: near the goal, what the image cannot tell (a box the border clips leaves translation
  // free along a line) is pulled towards the belief's height (base z) at this rate; 0: left alone. Only the
  // height, because the belief's horizontal position is where the object was demonstrated, not where it is.
  double belief_position_gain_per_s = 0.0;
  safety::GateLimits gate;

  double period_s() const { return 1.0 / rate_hz; }
};

// One cycle's inputs, gathered by the shell.
struct CycleInput {
  std::int64_t now_ns = 0;        // CLOCK_MONOTONIC at the start of the cycle
  bool features_present = false;  // false until the first accepted sample
  FeatureSample features;         // the newest accepted sample (possibly old: its age is checked here)
  bool perception_alive = false;  // DDS liveliness of the features source (control/feature_source.hpp)
  // How often another features writer took over as the source (the previous one fell silent): a change
  // while servoing or holding means the perception the session started with is gone.
  std::uint64_t features_source_changes = 0;
  bool feedback_new = false;  // the bus delivered feedback this cycle
  bus::RobotFeedback feedback;
  bus::BusHealth bus;
  std::int64_t late_ns = 0;  // how long after its deadline this cycle started (rt::Tick::late_ns)
  bool overrun = false;      // more than one period late
};

struct Transition {
  State from = State::idle;
  State to = State::idle;
  Reason reason = Reason::startup;
  ReasonText detail;  // numbers behind the reason, e.g. "feature age 0.104 s > 0.100 s"
  std::int64_t stamp_ns = 0;
  std::uint64_t count = 0;  // transitions since start
};

struct ControlStatus {
  std::uint64_t cycle = 0;
  std::int64_t stamp_ns = 0;
  State state = State::idle;
  Scheme scheme = Scheme::dvs;
  SigmaSplit split = SigmaSplit::paper;
  Transition transition;  // the last transition
  std::uint32_t fault_bits = fault_none;
  ReasonText fault_reason;  // the first latched fault
  double eta_px = 0.0;
  double alpha = 0.0;
  LawBranch branch = LawBranch::none;
  CornerFeatures error = CornerFeatures::Zero();
  Twist twist_requested = Twist::Zero();  // what the law asked for (before the gate)
  Twist twist_cmd = Twist::Zero();        // what the gate let through
  Twist sigma_base = Twist::Zero();
  Pose measured;
  Pose commanded;
  Pose belief;
  Eigen::Matrix<double, 10, 1> belief_state = Eigen::Matrix<double, 10, 1>::Zero();
  double belief_phase = 0.0;
  bool belief_valid = false;
  double sigma_weight = 0.0;            // how much of the NODE's σ is let through (SigmaSample::weight)
  bool node_outside_envelope = false;   // the NODE's belief is outside the demonstrations' envelope
  bool imitation_finished = false;      // τ past 1 and σ faded out
  FixedText<128> envelope_detail;       // which value left the envelope (empty inside)
  bool features_predicted = false;      // the law's features were moved to the present this cycle
  double prediction_s = 0.0;            // over how long (now − the features' reference time)
  std::uint64_t prediction_misses = 0;  // cycles the pose history could not cover the reference time
  std::uint32_t gate_flags = 0;
  double gate_scale = 1.0;
  std::uint64_t gate_interventions = 0;    // cycles in which the gate changed what the law asked for
  double feature_age_s = -1.0;             // -1: no features yet
  bool features_valid = false;             // the newest sample measured the target (false: lost, or none yet)
  double feedback_age_s = -1.0;            // -1: no feedback yet
  MeasuredSpeed measured_speed;            // the robot's mean speed over measured_speed_window_s
  std::uint32_t overruns_in_window = 0;    // overruns within timing.window_ns
  Twist acceleration_cmd = Twist::Zero();  // the gate's commanded acceleration this cycle
  bool perception_alive = false;
  std::uint64_t last_feature_seq = 0;
  std::uint64_t robot_commands_sent = 0;
};

struct CycleOutput {
  bus::RobotCommand command;
  bool bus_reset = false;  // the shell calls bus.reset() (after an accepted reset command)
};

// The answer to an operator command.
struct Ack {
  bool accepted = false;
  ReasonText text;
};

class Controller {
 public:
  // sigma: the NODE integrator, or nullptr when no model is loaded (then only DVS can run). The config must
  // have passed the schema's checks (valid gate limits, hold_decel_s ≥ the gate's stop time).
  Controller(const ControllerConfig& config, SigmaSource* sigma);

  // Operator commands, applied between cycles against the latest state.
  Ack arm();
  Ack start();
  Ack stop();
  Ack reset();
  Ack set_scheme(Scheme scheme, std::optional<SigmaSplit> split);
  Ack set_desired(const CornerFeatures& desired);
  // SIGTERM/SIGINT: decelerate to zero and go idle; the shell exits once at_rest().
  void shutdown();

  CycleOutput step(const CycleInput& in);

  State state() const { return status_.state; }
  // Idle or fault with the gate at rest and the robot disabled: safe to exit.
  bool at_rest() const;
  const ControlStatus& status() const { return status_; }
  const ControllerConfig& config() const { return config_; }

 private:
  void transition(State to, Reason reason, std::string_view detail = {});
  void latch_fault(Reason reason, std::string_view detail);
  bool features_fresh() const;
  Ack refuse(std::string_view why) const;
  Ack accept(std::string_view what) const;
  void watchdogs(const CycleInput& in);
  bool timing_watchdog(const CycleInput& in);
  bool motion_watchdogs();
  bool resume_sigma();
  Twist servo();
  bool restart_sigma();
  bool uses_features() const { return status_.scheme != Scheme::iil; }
  CornerFeatures predicted_features();
  Twist belief_tracking(const Pose& belief, bool position) const;
  // The robot's feedback counter as time: one control period per count (the robot answers every cycle).
  std::int64_t robot_time_ns(std::uint64_t sequence) const {
    return static_cast<std::int64_t>(sequence) * std::llround(1e9 / config_.rate_hz);
  }

  ControllerConfig config_;
  SigmaSource* sigma_;
  safety::SafetyGate gate_;
  PoseHistory poses_;
  // The same poses on the robot's own clock (its feedback counter, one per robot cycle) for the
  // measured-motion watchdog: a burst of feedback that arrives at once after a stall on the way (a loaded VM,
  // a switch) carries many robot cycles under nearly one reception stamp, which on the reception clock alone
  // reads as speed.
  PoseHistory robot_poses_;
  std::uint64_t last_robot_sequence_ = 0;
  ControlStatus status_;
  std::int64_t now_ns_ = 0;
  bool have_feedback_ = false;
  bus::RobotFeedback feedback_;
  bool features_present_ = false;
  FeatureSample features_;
  double converged_for_s_ = 0.0;
  bool robot_enabled_ = false;
  std::uint64_t command_sequence_ = 0;
  bool bus_reset_pending_ = false;
  std::uint32_t bus_faults_ = bus::bus_fault_none;
  TimingWatch timing_;
  // σ must start again from the measured state before servoing resumes: the scheme or s* changed since the
  // NODE last ran (set_scheme/set_desired outside servoing), so its belief describes another task.
  bool sigma_restart_needed_ = false;
  std::uint64_t session_source_changes_ = 0;  // CycleInput::features_source_changes when servoing started
  std::uint64_t source_changes_ = 0;          // the latest one seen
};

}  // namespace ildvs::control
