// Quaternion / SO(3) maps. Two conventions meet here and both are named explicitly:
//  - the half-angle logarithm of the paper and il-dvs: Log(q) = acos(w)·v/‖v‖, ‖Log(q)‖ = θ/2 (docs/design.md
//  §3.5);
//  - rotation vectors φ = θ·axis = 2·Log(q), the argument of the SO(3) Jacobians.
// Quaternions are Hamilton (Eigen), unit, (w, x, y, z).
#pragma once

#include <span>

#include "core/types.hpp"

namespace ildvs {

// q or −q, whichever has w ≥ 0: both are the same rotation; Log needs one hemisphere.
Eigen::Quaterniond canonical_hemisphere(const Eigen::Quaterniond& q);

// q or −q, whichever is closer to `reference` (q·reference ≥ 0): keeps a sequence of samples continuous.
Eigen::Quaterniond align_hemisphere(const Eigen::Quaterniond& q, const Eigen::Quaterniond& reference);

// Half-angle logarithm, taken in the canonical hemisphere, so ‖quat_log(q)‖ ∈ [0, π/2].
Eigen::Vector3d quat_log(const Eigen::Quaterniond& q);

// Inverse of quat_log: (cos‖u‖, sin‖u‖·u/‖u‖).
Eigen::Quaterniond quat_exp(const Eigen::Vector3d& u);

// Rotation vector θ·axis with θ ∈ [0, π].
Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q);
Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& phi);

// [v]×, the cross-product matrix.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

// Right Jacobian of SO(3) at rotation vector φ: Exp(φ + δ) ≈ Exp(φ)·Exp(J_r(φ)·δ), so the body angular
// velocity of R(t) = Exp(φ(t)) is ω_body = J_r(φ)·φ̇.
Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& phi);

// The paper's orientation error ε = ‖Log(q ⊗ q̄_goal)‖ (half-angle, radians).
double orientation_error(const Eigen::Quaterniond& q, const Eigen::Quaterniond& goal);

// The full rotation angle between q and goal, in degrees (= 2ε in degrees).
double angle_between_deg(const Eigen::Quaterniond& q, const Eigen::Quaterniond& goal);

// The mean of orientations: the normalised sum of the quaternions, each first put in the hemisphere of the
// first (the chordal L2 mean; it minimises Σ‖R − R_i‖²_F and is exact for two, good for spreads well below
// 180°). Identity for an empty span.
Eigen::Quaterniond mean_orientation(std::span<const Eigen::Quaterniond> orientations);

}  // namespace ildvs
