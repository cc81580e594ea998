// Rigid transforms and twist changes of frame between camera, end effector and robot base.
//
// Conventions: a_T_b is the pose of frame b in frame a. A *body twist* of a frame is its velocity expressed
// in itself. The robot is commanded with the end effector's *base twist*: the linear velocity of the
// end-effector origin and the angular velocity, both expressed in base axes (libfranka's Cartesian velocity
// convention). It is not the spatial twist, whose linear part is the velocity of the point at the base origin
// (docs/design.md §7).
#pragma once

#include "core/types.hpp"

namespace ildvs {

Pose compose(const Pose& a_T_b, const Pose& b_T_c);
Pose inverse(const Pose& a_T_b);
Eigen::Vector3d transform_point(const Pose& a_T_b, const Eigen::Vector3d& p_b);

// Adjoint of a_T_b, twist order (v, ω): maps a body twist given at frame b to the same rigid-body motion's
// body twist at frame a, for frames a and b fixed to one body: [R, [p]×R; 0, R].
Matrix6d adjoint(const Pose& a_T_b);

// Camera body twist → end-effector body twist, with ee_T_cam the hand-eye extrinsics.
Twist camera_to_ee(const Twist& twist_camera, const Pose& ee_T_cam);
// End-effector body twist → camera body twist.
Twist ee_to_camera(const Twist& twist_ee, const Pose& ee_T_cam);

// End-effector body twist → base twist (rotate both parts into base axes), and back.
Twist ee_to_base(const Twist& twist_ee, const Eigen::Quaterniond& base_R_ee);
Twist base_to_ee(const Twist& twist_base, const Eigen::Quaterniond& base_R_ee);

// Camera body twist → end-effector base twist, and back: the two changes above chained.
Twist camera_to_base(const Twist& twist_camera, const Pose& ee_T_cam, const Eigen::Quaterniond& base_R_ee);
Twist base_to_camera(const Twist& twist_base, const Pose& ee_T_cam, const Eigen::Quaterniond& base_R_ee);

// The pose reached from base_T_ee moving at the base twist for dt seconds (constant twist, first order in
// position, exact rotation: q ← Exp(ω·dt) ⊗ q).
Pose integrate_base_twist(const Pose& base_T_ee, const Twist& twist_base, double dt);

}  // namespace ildvs
