#include "kinematics/dh_chain.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "core/frames.hpp"

namespace ildvs::kinematics {
namespace {

Eigen::Isometry3d to_isometry(const Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = p.orientation.normalized().toRotationMatrix();
  t.translation() = p.position;
  return t;
}

Eigen::Isometry3d joint_transform(DhConvention convention, const DhJoint& j, double q) {
  const double theta = q + j.theta_offset;
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(j.alpha), sa = std::sin(j.alpha);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  if (convention == DhConvention::standard) {
    r << ct, -st * ca, st * sa, st, ct * ca, -ct * sa, 0, sa, ca;
    t.translation() << j.a * ct, j.a * st, j.d;
  } else {
    r << ct, -st, 0, st * ca, ct * ca, -sa, st * sa, ct * sa, ca;
    t.translation() << j.a, -sa * j.d, ca * j.d;
  }
  t.linear() = r;
  return t;
}

Pose to_pose(const Eigen::Isometry3d& t) {
  Pose p;
  p.position = t.translation();
  p.orientation = Eigen::Quaterniond(t.linear()).normalized();
  return p;
}

}  // namespace

std::string validate(const KinematicChain& c) {
  std::ostringstream s;
  if (c.joints.empty() || c.dof() > kMaxJoints) {
    s << "needs 1.." << kMaxJoints << " joints, has " << c.joints.size();
    return s.str();
  }
  for (int i = 0; i < c.dof(); ++i) {
    const DhJoint& j = c.joints[i];
    if (!std::isfinite(j.a) || !std::isfinite(j.d) || !std::isfinite(j.alpha) ||
        !std::isfinite(j.theta_offset) || !std::isfinite(j.min) || !std::isfinite(j.max) ||
        !std::isfinite(j.max_velocity)) {
      s << "joint " << i + 1 << ": non-finite parameter";
      return s.str();
    }
    if (!(j.min < j.max)) {
      s << "joint " << i + 1 << ": min " << j.min << " is not below max " << j.max;
      return s.str();
    }
    if (!(j.max_velocity > 0.0)) {
      s << "joint " << i + 1 << ": max_velocity " << j.max_velocity << " must be positive";
      return s.str();
    }
  }
  return {};
}

Pose forward_kinematics(const KinematicChain& c, const JointVector& q) {
  Eigen::Isometry3d t = to_isometry(c.base_T_link0);
  for (int i = 0; i < c.dof(); ++i)
    t = t * joint_transform(c.convention, c.joints[i], q(i));
  return to_pose(t * to_isometry(c.flange_T_tool));
}

Pose forward_kinematics(const KinematicChain& c, const JointVector& q, Jacobian& jac) {
  const int n = c.dof();
  jac.setZero(6, n);
  // Joint i rotates about the z axis of its own frame: in the standard convention that is frame i-1 (before
  // the joint transform), in the modified convention frame i (after it).
  std::array<Eigen::Vector3d, kMaxJoints> axis, origin;
  Eigen::Isometry3d t = to_isometry(c.base_T_link0);
  for (int i = 0; i < n; ++i) {
    if (c.convention == DhConvention::standard) {
      axis[i] = t.linear().col(2);
      origin[i] = t.translation();
      t = t * joint_transform(c.convention, c.joints[i], q(i));
    } else {
      t = t * joint_transform(c.convention, c.joints[i], q(i));
      axis[i] = t.linear().col(2);
      origin[i] = t.translation();
    }
  }
  t = t * to_isometry(c.flange_T_tool);
  const Eigen::Vector3d p_ee = t.translation();
  for (int i = 0; i < n; ++i) {
    jac.block<3, 1>(0, i) = axis[i].cross(p_ee - origin[i]);
    jac.block<3, 1>(3, i) = axis[i];
  }
  return to_pose(t);
}

bool within_limits(const KinematicChain& c, const JointVector& q, double tolerance) {
  for (int i = 0; i < c.dof(); ++i) {
    if (q(i) < c.joints[i].min - tolerance || q(i) > c.joints[i].max + tolerance) return false;
  }
  return true;
}

JointVector clamp_to_limits(const KinematicChain& c, const JointVector& q) {
  JointVector out = q;
  for (int i = 0; i < c.dof(); ++i)
    out(i) = std::clamp(q(i), c.joints[i].min, c.joints[i].max);
  return out;
}

}  // namespace ildvs::kinematics
