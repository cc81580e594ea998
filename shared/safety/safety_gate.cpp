#include "safety/safety_gate.hpp"

#include <algorithm>
#include <cmath>

#include "core/frames.hpp"

namespace ildvs::safety {
namespace {

// Relative slack on the limit checks so that rounding in the last bit does not reject the exact boundary.
constexpr double limit_slack = 1e-12;
// Bisection steps when the jerk-limited acceleration is not admissible: the segment is resolved to 2⁻³⁰.
constexpr int bisection_steps = 30;
// Velocity (m/s, rad/s) below which a stop is complete (with acceleration below rest_residue / dt).
constexpr double rest_residue = 1e-12;

bool positive_finite(double x) {
  return std::isfinite(x) && x > 0.0;
}

bool is_valid(const MotionLimits& m) {
  return positive_finite(m.velocity_norm) && positive_finite(m.acceleration) && positive_finite(m.jerk) &&
         m.velocity_axis.allFinite() && (m.velocity_axis.array() > 0.0).all();
}

// The set K of allowed velocities of a group: the norm ball intersected with the per-axis box (convex).
bool in_velocity_set(const MotionLimits& m, const Eigen::Vector3d& v) {
  if (v.norm() > m.velocity_norm * (1.0 + limit_slack)) return false;
  return (v.array().abs() <= m.velocity_axis.array() * (1.0 + limit_slack)).all();
}

// An acceleration a is admissible from velocity v if it respects the acceleration limit and, after this
// cycle, ramping it down to zero at the jerk limit (which moves the velocity by a‖a‖/(2J) along a) stays
// inside K. Keeping this invariant every cycle is what guarantees that braking is always possible without
// breaking the jerk limit.
bool admissible(const MotionLimits& m, double dt, const Eigen::Vector3d& v, const Eigen::Vector3d& a) {
  const double an = a.norm();
  if (an > m.acceleration * (1.0 + limit_slack)) return false;
  return in_velocity_set(m, v + a * (dt + an / (2.0 * m.jerk)));
}

// One group through the rate limiter; v and a are the group's state (last commanded velocity and
// acceleration). Returns true when the result differs from the request.
bool rate_limit(const MotionLimits& m, double dt, const Eigen::Vector3d& request, Eigen::Vector3d& v,
                Eigen::Vector3d& a) {
  // The acceleration that reaches the request: in one cycle when that is gentle enough, otherwise no more
  // than the acceleration from which a jerk-limited ramp-down lands on the request (√(2J‖Δv‖)): no overshoot.
  const Eigen::Vector3d dv = request - v;
  const double dv_norm = dv.norm();
  Eigen::Vector3d wanted = Eigen::Vector3d::Zero();
  if (dv_norm > 0.0) wanted = dv * (std::min(dv_norm / dt, std::sqrt(2.0 * m.jerk * dv_norm)) / dv_norm);

  // Jerk limit: the acceleration moves by at most J·dt per cycle.
  const double max_step = m.jerk * dt;
  const Eigen::Vector3d step = wanted - a;
  const double step_norm = step.norm();
  Eigen::Vector3d next = step_norm > max_step ? (a + step * (max_step / step_norm)).eval() : wanted;

  // Acceleration limit against the velocity headroom. `fallback` (the current acceleration ramped towards
  // zero by one jerk step) is admissible whenever the invariant held last cycle; the answer is the admissible
  // point of the segment fallback → next closest to next. Every point of the segment respects the jerk limit
  // (both ends do).
  if (!admissible(m, dt, v, next)) {
    const double a_norm = a.norm();
    const Eigen::Vector3d fallback =
        a_norm > max_step ? (a * (1.0 - max_step / a_norm)).eval() : Eigen::Vector3d::Zero().eval();
    double lo = 0.0;
    double hi = 1.0;
    for (int i = 0; i < bisection_steps; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (admissible(m, dt, v, fallback + mid * (next - fallback))) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    next = fallback + lo * (next - fallback);
  }
  a = next;
  v += next * dt;
  // Stopping ends exactly at zero. A residue below rest_residue is rounding, not motion, and it would never
  // leave by itself: once |v_i| < 1e-162 the squared norm underflows, ‖dv‖ reads 0 and the velocity freezes
  // (seen at ~1e-164 m/s after 9 of 200 random motions), so at_rest() would never hold.
  if (request.isZero(0.0) && v.lpNorm<Eigen::Infinity>() < rest_residue &&
      a.lpNorm<Eigen::Infinity>() < rest_residue / dt) {
    v.setZero();
    a.setZero();
  }
  return (v - request).norm() > limit_slack * (1.0 + request.norm());
}

}  // namespace

bool is_valid(const GateLimits& l) {
  return is_valid(l.linear) && is_valid(l.angular) && l.workspace.min.allFinite() &&
         l.workspace.max.allFinite() && (l.workspace.min.array() < l.workspace.max.array()).all() &&
         std::isfinite(l.wall_brake_fraction) && l.wall_brake_fraction > 0.0 && l.wall_brake_fraction <= 1.0;
}

double stop_time_bound(const MotionLimits& m, double dt) {
  return m.velocity_norm / m.acceleration + 3.0 * m.acceleration / m.jerk + 2.0 * dt;
}

ScaleResult velocity_scale(const GateLimits& l, const Twist& twist, const Eigen::Vector3d& position) {
  ScaleResult r;
  const auto limit = [&r](double magnitude, double allowed, GateFlag flag) {
    if (magnitude > allowed) {
      r.scale = std::min(r.scale, allowed / magnitude);
      r.flags |= flag;
    }
  };
  limit(twist.head<3>().norm(), l.linear.velocity_norm, gate_velocity_scaled);
  limit(twist.tail<3>().norm(), l.angular.velocity_norm, gate_velocity_scaled);
  for (int i = 0; i < 3; ++i) {
    limit(std::abs(twist[i]), l.linear.velocity_axis[i], gate_velocity_scaled);
    limit(std::abs(twist[3 + i]), l.angular.velocity_axis[i], gate_velocity_scaled);
  }
  // Towards a wall at distance d, no faster than the speed from which braking at a fraction of the
  // acceleration limit stops at the wall; outside the box (or on the wall) nothing more may move outwards.
  const double brake = l.wall_brake_fraction * l.linear.acceleration;
  for (int i = 0; i < 3; ++i) {
    const double vi = twist[i];
    if (vi == 0.0) continue;
    const double distance = vi > 0.0 ? l.workspace.max[i] - position[i] : position[i] - l.workspace.min[i];
    limit(std::abs(vi), distance > 0.0 ? std::sqrt(2.0 * brake * distance) : 0.0, gate_wall_scaled);
  }
  return r;
}

SafetyGate::SafetyGate(const GateLimits& limits, double dt) : limits_(limits), dt_(dt) {}

void SafetyGate::reset(const Pose& measured) {
  velocity_.setZero();
  acceleration_.setZero();
  target_ = measured;
}

GateOutput SafetyGate::step(const Twist& requested_base) {
  GateOutput out;
  Twist request = Twist::Zero();
  if (requested_base.allFinite()) {
    const ScaleResult s = velocity_scale(limits_, requested_base, target_.position);
    request = s.scale * requested_base;
    out.scale = s.scale;
    out.flags |= s.flags;
  } else {
    // A controlled stop: the request becomes zero and still goes through the limiter, so even the stop
    // respects the acceleration and jerk limits. The caller latches the fault.
    out.scale = 0.0;
    out.flags |= gate_non_finite_input;
  }

  Eigen::Vector3d v_lin = velocity_.head<3>();
  Eigen::Vector3d a_lin = acceleration_.head<3>();
  Eigen::Vector3d v_ang = velocity_.tail<3>();
  Eigen::Vector3d a_ang = acceleration_.tail<3>();
  const bool lin_limited = rate_limit(limits_.linear, dt_, request.head<3>(), v_lin, a_lin);
  const bool ang_limited = rate_limit(limits_.angular, dt_, request.tail<3>(), v_ang, a_ang);
  if (lin_limited || ang_limited) out.flags |= gate_rate_limited;
  velocity_ << v_lin, v_ang;
  acceleration_ << a_lin, a_ang;

  Pose next = integrate_base_twist(target_, velocity_, dt_);
  const Eigen::Vector3d clamped =
      next.position.cwiseMax(limits_.workspace.min).cwiseMin(limits_.workspace.max);
  if (clamped != next.position) out.flags |= gate_workspace_clamped;
  next.position = clamped;
  target_ = next;

  out.velocity_base = velocity_;
  out.acceleration_base = acceleration_;
  out.target = target_;
  return out;
}

}  // namespace ildvs::safety
