// The NODE's state x = (f, p, r) ∈ R¹⁰ and its link to SI poses and twists (docs/design.md §3.5). One place
// for the scales, the goal-relative orientation and the time scaling, used by the preprocessing of
// demonstrations, by training evaluation and by the run-time integrator.
//
//   f = NodeFeatures 100·(u_min/W, v_min/H, u_max/W, v_max/H)   (core/box_features.hpp)
//   p = position_scale · p_base [m]                            (100: centimetres)
//   r = orientation_scale · Log(q_g⁻¹ ⊗ q)                     (100 · half-angle vector, core/so3.hpp)
//
// Time: the network is trained on τ ∈ [0, 1] over T demo samples; at run time dτ/dt = f_demo / (T − 1).
#pragma once

#include "core/types.hpp"

namespace ildvs::node {

inline constexpr int kStateSize = 10;
using StateVector = Eigen::Matrix<double, kStateSize, 1>;

// Offsets of the three blocks in x.
inline constexpr int kFeatureOffset = 0;
inline constexpr int kPositionOffset = 4;
inline constexpr int kOrientationOffset = 7;

struct StateMap {
  double position_scale = 100.0;                             // state units per metre
  double orientation_scale = 100.0;                          // state units per radian of half-angle vector
  Eigen::Quaterniond goal = Eigen::Quaterniond::Identity();  // q_g, unit

  // x from NODE features and an end-effector pose in the base frame (metres).
  StateVector to_state(const NodeFeatures& f, const Pose& base_T_ee) const;
  // r of an orientation: orientation_scale · Log(q_g⁻¹ ⊗ q), in the hemisphere w ≥ 0 of q_g⁻¹ ⊗ q.
  Eigen::Vector3d orientation_state(const Eigen::Quaterniond& q) const;

  NodeFeatures features(const StateVector& x) const { return x.segment<4>(kFeatureOffset); }
  // The pose x encodes: p / position_scale, q_g ⊗ Exp(r / orientation_scale).
  Pose pose(const StateVector& x) const;

  // The end-effector base twist (m/s, rad/s) of a motion through state x at state rate ẋ = dx/dt (per second,
  // time scaling already applied). Linear: ṗ / position_scale. Angular: with ρ = r / orientation_scale the
  // rotation is q_g ⊗ Exp_SO3(2ρ), whose body angular velocity is ω_body = J_r(2ρ)·2ρ̇ (q_g is constant and
  // drops out), turned into base axes by the orientation at x.
  Twist base_twist(const StateVector& x, const StateVector& x_rate) const;
};

}  // namespace ildvs::node
