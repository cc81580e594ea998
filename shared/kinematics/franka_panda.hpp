// The default kinematic description: Franka Emika Panda, modified DH parameters and joint limits as published
// by Franka (Control Interface documentation), end effector at the flange (no hand).
#pragma once

#include "kinematics/dh_chain.hpp"

namespace ildvs::kinematics {

KinematicChain franka_panda();
// Franka's "ready" pose (0, −π/4, 0, −3π/4, 0, π/2, π/4): well inside the limits, far from singularities.
JointVector franka_panda_ready();

}  // namespace ildvs::kinematics
