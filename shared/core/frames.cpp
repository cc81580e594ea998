#include "core/frames.hpp"

#include "core/so3.hpp"

namespace ildvs {

Pose compose(const Pose& ab, const Pose& bc) {
  return {ab.position + ab.orientation * bc.position, (ab.orientation * bc.orientation).normalized()};
}

Pose inverse(const Pose& ab) {
  const Eigen::Quaterniond q = ab.orientation.conjugate();
  return {-(q * ab.position), q};
}

Eigen::Vector3d transform_point(const Pose& ab, const Eigen::Vector3d& p) {
  return ab.position + ab.orientation * p;
}

Matrix6d adjoint(const Pose& ab) {
  const Eigen::Matrix3d r = ab.orientation.toRotationMatrix();
  Matrix6d m = Matrix6d::Zero();
  m.topLeftCorner<3, 3>() = r;
  m.topRightCorner<3, 3>() = skew(ab.position) * r;
  m.bottomRightCorner<3, 3>() = r;
  return m;
}

Twist camera_to_ee(const Twist& v, const Pose& ee_T_cam) {
  return adjoint(ee_T_cam) * v;
}

Twist ee_to_camera(const Twist& v, const Pose& ee_T_cam) {
  return adjoint(inverse(ee_T_cam)) * v;
}

Twist ee_to_base(const Twist& v, const Eigen::Quaterniond& base_R_ee) {
  Twist out;
  out.head<3>() = base_R_ee * v.head<3>();
  out.tail<3>() = base_R_ee * v.tail<3>();
  return out;
}

Twist base_to_ee(const Twist& v, const Eigen::Quaterniond& base_R_ee) {
  return ee_to_base(v, base_R_ee.conjugate());
}

Twist camera_to_base(const Twist& v, const Pose& ee_T_cam, const Eigen::Quaterniond& base_R_ee) {
  return ee_to_base(camera_to_ee(v, ee_T_cam), base_R_ee);
}

Twist base_to_camera(const Twist& v, const Pose& ee_T_cam, const Eigen::Quaterniond& base_R_ee) {
  return ee_to_camera(base_to_ee(v, base_R_ee), ee_T_cam);
}

Pose integrate_base_twist(const Pose& base_T_ee, const Twist& v, double dt) {
  return {base_T_ee.position + dt * v.head<3>(),
          (from_rotation_vector(dt * v.tail<3>()) * base_T_ee.orientation).normalized()};
}

}  // namespace ildvs
