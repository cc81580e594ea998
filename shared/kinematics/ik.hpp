// Damped-least-squares inverse kinematics with joint position and velocity limits (the joint-mode backend
// turns each cycle's Cartesian target into joint targets with it). Fixed-size maths only: no allocation.
//
// Step: Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e, e = (p* − p, Log(R* Rᵀ)) in base axes. Joints that the step would push
// past a limit are clamped to it and removed from the next solve of the same iteration (their Jacobian column
// zeroed), so the remaining joints make up for them instead of the solution stalling against the limit.
#pragma once

#include "kinematics/dh_chain.hpp"

namespace ildvs::kinematics {

struct IkParams {
  double damping = 0.02;  // λ; larger is steadier near singularities, slower to converge
  int max_iterations = 100;
  double position_tolerance = 1e-5;     // m
  double orientation_tolerance = 1e-5;  // rad
  double max_step = 0.2;                // rad per joint per iteration (keeps linearisation honest)
};

struct IkResult {
  JointVector q;
  int iterations = 0;
  double position_error = 0.0;     // m, at q
  double orientation_error = 0.0;  // rad, at q
  bool converged = false;
};

// Iterates from `seed` (clamped to the limits first) until both tolerances hold or max_iterations.
IkResult solve_ik(const KinematicChain& chain, const Pose& target, const JointVector& seed,
                  const IkParams& params);

// One control cycle: solve from the previous joint target, then limit each joint's change to max_velocity·dt
// (the result is then within both limits; `converged` false when the limits kept it from reaching the
// target).
IkResult track_ik(const KinematicChain& chain, const Pose& target, const JointVector& previous, double dt,
                  const IkParams& params);

}  // namespace ildvs::kinematics
