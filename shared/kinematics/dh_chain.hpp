// A serial arm described by Denavit–Hartenberg parameters (standard or Craig's modified convention), with
// joint position and velocity limits. Joint vectors are Eigen vectors with a fixed maximum size, so nothing
// here allocates at run time (the chain's joint list is built once from config).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/types.hpp"

namespace ildvs::kinematics {

inline constexpr int kMaxJoints = 8;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
// Columns: joints; rows: the end effector's base twist (v of the end-effector origin, ω), both in base axes
// (core/frames.hpp's convention for commanding the robot).
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;

enum class DhConvention {
  standard,  // T = Rz(θ) Tz(d) Tx(a) Rx(α)
  modified,  // Craig: T = Rx(α) Tx(a) Rz(θ) Tz(d), with α and a of the row (Franka's table layout)
};

struct DhJoint {
  double a = 0.0;             // m
  double d = 0.0;             // m
  double alpha = 0.0;         // rad
  double theta_offset = 0.0;  // rad, added to the joint angle
  double min = 0.0;           // rad
  double max = 0.0;           // rad
  double max_velocity = 0.0;  // rad/s
};

struct KinematicChain {
  std::string name;
  DhConvention convention = DhConvention::modified;
  std::vector<DhJoint> joints;
  Pose base_T_link0;   // mounting of the first link in the robot base frame
  Pose flange_T_tool;  // the end effector (tool centre point) in the last link's frame

  int dof() const { return static_cast<int>(joints.size()); }
};

// Checks a description: 1..kMaxJoints joints, min < max, max_velocity > 0, finite values. Empty string when
// valid, else the first problem ("joint 3: min 1.2 is not below max 0.4").
std::string validate(const KinematicChain& chain);

Pose forward_kinematics(const KinematicChain& chain, const JointVector& q);
// The end-effector pose and its geometric Jacobian in one pass.
Pose forward_kinematics(const KinematicChain& chain, const JointVector& q, Jacobian& jacobian);

bool within_limits(const KinematicChain& chain, const JointVector& q, double tolerance = 0.0);
JointVector clamp_to_limits(const KinematicChain& chain, const JointVector& q);

}  // namespace ildvs::kinematics
