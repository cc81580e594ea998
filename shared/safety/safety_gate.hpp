// The one safety gate (docs/design.md §5): the last stage before the robot bus, through which every command
// passes.
//
//  1. NaN/Inf in the requested twist → the gate reports a fault and brings the robot to a controlled stop.
//  2. Direction-preserving scaling: one factor s ∈ [0, 1] on the whole 6-D twist so that every per-axis
//     and norm velocity limit holds and the end effector slows down before a workspace wall. The motion
//     keeps its direction.
//  3. Rate limiting per group (linear, angular) like libfranka's limiter: the jerk is clamped first, then
//     the acceleration is clamped against the remaining velocity headroom. The headroom test here is exact
//     rather than libfranka's linearised one: an acceleration is accepted only if braking from it at the
//     jerk limit still stays inside the velocity limits, so velocity, acceleration and jerk limits hold
//     together at every cycle.
//  4. The twist is integrated into the pose target, whose position is clamped into the workspace box.
//
// Pure code: no I/O, no allocation, no exceptions; the state is the last commanded twist, acceleration
// and target.
#pragma once

#include <cstdint>
#include <string_view>

#include "core/types.hpp"

namespace ildvs::safety {

// Limits on one 3-vector group (linear: m/s, m/s², m/s³; angular: rad/s, rad/s², rad/s³).
struct MotionLimits {
  double velocity_norm = 0.0;                               // ‖v‖ ≤ this
  Eigen::Vector3d velocity_axis = Eigen::Vector3d::Zero();  // |v_i| ≤ this_i (base axes)
  double acceleration = 0.0;                                // ‖a‖ ≤ this
  double jerk = 0.0;                                        // ‖Δa‖/dt ≤ this
};

// The box the end-effector target position must stay in (base frame, metres).
struct Workspace {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();

  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

struct GateLimits {
  MotionLimits linear;
  MotionLimits angular;
  Workspace workspace;
  // Speed allowed towards a wall at distance d: sqrt(2 · fraction · linear.acceleration · d).
  double wall_brake_fraction = 0.5;
};

// Everything finite and positive, min < max, fraction in (0, 1]. The config schema names the offending key;
// this is the last check before a gate is built.
bool is_valid(const GateLimits& limits);

// An upper bound on the time the rate limiter needs to bring one group from any state it can be in (‖v‖ ≤ V,
// ‖a‖ ≤ A) to rest: V/A + 3A/J plus two periods of discretisation.
double stop_time_bound(const MotionLimits& limits, double dt);

// What the gate did this cycle (bits; several may be set).
enum GateFlag : std::uint32_t {
  gate_none = 0,
  gate_velocity_scaled = 1u << 0,    // the requested twist exceeded a velocity limit and was scaled down
  gate_wall_scaled = 1u << 1,        // scaled down because the target approaches a workspace wall
  gate_rate_limited = 1u << 2,       // jerk or acceleration limiting changed the twist
  gate_workspace_clamped = 1u << 3,  // the integrated target left the box and was clamped
  gate_non_finite_input = 1u << 4,   // NaN/Inf requested: fault, controlled stop
};

struct GateOutput {
  Twist velocity_base = Twist::Zero();  // the gated end-effector base twist
  Twist acceleration_base = Twist::Zero();
  Pose target;         // base_T_ee target after this cycle
  double scale = 1.0;  // the direction-preserving factor applied to the request
  std::uint32_t flags = gate_none;
  bool fault() const { return (flags & gate_non_finite_input) != 0; }
};

// The factor s ∈ [0, 1] such that s·twist satisfies every velocity limit (per axis and norm, both groups) and
// the wall taper at `position`; 1 when nothing needs scaling. Precondition: twist finite.
struct ScaleResult {
  double scale = 1.0;
  std::uint32_t flags = gate_none;  // gate_velocity_scaled and/or gate_wall_scaled
};
ScaleResult velocity_scale(const GateLimits& limits, const Twist& twist, const Eigen::Vector3d& position);

class SafetyGate {
 public:
  // dt: the command period, fixed (the robot interpolates at the rate it is commanded). Precondition:
  // is_valid(limits), dt > 0.
  SafetyGate(const GateLimits& limits, double dt);

  // Starts from rest at `measured` (the robot's pose). Only meaningful when the robot is not moving.
  void reset(const Pose& measured);

  // One cycle: the requested end-effector base twist in, the gated twist and the next target out.
  GateOutput step(const Twist& requested_base);

  // Twist and acceleration commanded last cycle; the target the robot is being driven to.
  const Twist& velocity() const { return velocity_; }
  const Twist& acceleration() const { return acceleration_; }
  const Pose& target() const { return target_; }
  bool at_rest() const { return velocity_.isZero(0.0) && acceleration_.isZero(0.0); }
  const GateLimits& limits() const { return limits_; }
  double dt() const { return dt_; }

 private:
  GateLimits limits_;
  double dt_;
  Twist velocity_ = Twist::Zero();
  Twist acceleration_ = Twist::Zero();
  Pose target_;
};

}  // namespace ildvs::safety
