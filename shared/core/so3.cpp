#include "core/so3.hpp"

#include <cmath>
#include <numbers>

namespace ildvs {

Eigen::Quaterniond canonical_hemisphere(const Eigen::Quaterniond& q) {
  return q.w() < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
}

Eigen::Quaterniond align_hemisphere(const Eigen::Quaterniond& q, const Eigen::Quaterniond& reference) {
  return q.dot(reference) < 0.0 ? Eigen::Quaterniond(-q.coeffs()) : q;
}

Eigen::Vector3d quat_log(const Eigen::Quaterniond& q_in) {
  const Eigen::Quaterniond q = canonical_hemisphere(q_in);
  const Eigen::Vector3d v = q.vec();
  const double s = v.norm();
  // atan2(s, w) equals acos(w) for unit q but keeps full precision near the identity, where acos loses it;
  // atan2(s, w)/s → 1 as s → 0 (first-order Taylor below 1e-12 is exact to double precision).
  if (s < 1e-12) return v / (q.w() > 0.0 ? q.w() : 1.0);
  return std::atan2(s, q.w()) / s * v;
}

Eigen::Quaterniond quat_exp(const Eigen::Vector3d& u) {
  const double a = u.norm();
  const double sinc = a < 1e-8 ? 1.0 - a * a / 6.0 : std::sin(a) / a;
  Eigen::Quaterniond q;
  q.w() = std::cos(a);
  q.vec() = sinc * u;
  return q;
}

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  return 2.0 * quat_log(q);
}

Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& phi) {
  return quat_exp(0.5 * phi);
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Matrix3d right_jacobian(const Eigen::Vector3d& phi) {
  const double t = phi.norm();
  const Eigen::Matrix3d k = skew(phi);
  // J_r = I − (1 − cos θ)/θ² [φ]× + (θ − sin θ)/θ³ [φ]×²; Taylor coefficients near θ = 0.
  double a;
  double b;
  if (t < 1e-4) {
    const double t2 = t * t;
    a = 0.5 - t2 / 24.0;
    b = 1.0 / 6.0 - t2 / 120.0;
  } else {
    a = (1.0 - std::cos(t)) / (t * t);
    b = (t - std::sin(t)) / (t * t * t);
  }
  return Eigen::Matrix3d::Identity() - a * k + b * k * k;
}

double orientation_error(const Eigen::Quaterniond& q, const Eigen::Quaterniond& goal) {
  return quat_log(q * goal.conjugate()).norm();
}

double angle_between_deg(const Eigen::Quaterniond& q, const Eigen::Quaterniond& goal) {
  return 2.0 * orientation_error(q, goal) * 180.0 / std::numbers::pi;
}

Eigen::Quaterniond mean_orientation(std::span<const Eigen::Quaterniond> qs) {
  if (qs.empty()) return Eigen::Quaterniond::Identity();
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (const auto& q : qs)
    sum += align_hemisphere(q.normalized(), qs.front()).coeffs();
  return Eigen::Quaterniond(sum.normalized());
}

}  // namespace ildvs
