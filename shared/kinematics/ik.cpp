#include "kinematics/ik.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "core/so3.hpp"

namespace ildvs::kinematics {
namespace {

Vector6d pose_error(const Pose& target, const Pose& current) {
  Vector6d e;
  e.head<3>() = target.position - current.position;
  e.tail<3>() = rotation_vector(target.orientation * current.orientation.conjugate());
  return e;
}

void measure(const Vector6d& e, IkResult& r) {
  r.position_error = e.head<3>().norm();
  r.orientation_error = e.tail<3>().norm();
}

}  // namespace

IkResult solve_ik(const KinematicChain& chain, const Pose& target, const JointVector& seed,
                  const IkParams& params) {
  const int n = chain.dof();
  IkResult r;
  r.q = clamp_to_limits(chain, seed);
  Jacobian jac(6, n);
  const Matrix6d damping = params.damping * params.damping * Matrix6d::Identity();
  for (r.iterations = 0;; ++r.iterations) {
    const Pose current = forward_kinematics(chain, r.q, jac);
    const Vector6d e = pose_error(target, current);
    measure(e, r);
    r.converged =
        r.position_error <= params.position_tolerance && r.orientation_error <= params.orientation_tolerance;
    if (r.converged || r.iterations >= params.max_iterations) break;

    JointVector dq(n);
    // At most n passes: each one freezes at least one more joint or ends the loop.
    for (int pass = 0; pass < n; ++pass) {
      const Eigen::LDLT<Matrix6d> solver(jac * jac.transpose() + damping);
      dq = jac.transpose() * solver.solve(e);
      const double largest = dq.cwiseAbs().maxCoeff();
      if (largest > params.max_step) dq *= params.max_step / largest;
      bool froze = false;
      for (int i = 0; i < n; ++i) {
        const double next = r.q(i) + dq(i);
        if ((next > chain.joints[i].max || next < chain.joints[i].min) && jac.col(i).squaredNorm() > 0.0) {
          jac.col(i).setZero();
          froze = true;
        }
      }
      if (!froze) break;
    }
    r.q = clamp_to_limits(chain, r.q + dq);
  }
  return r;
}

IkResult track_ik(const KinematicChain& chain, const Pose& target, const JointVector& previous, double dt,
                  const IkParams& params) {
  IkResult r = solve_ik(chain, target, previous, params);
  bool limited = false;
  for (int i = 0; i < chain.dof(); ++i) {
    const double step = chain.joints[i].max_velocity * dt;
    const double dq = std::clamp(r.q(i) - previous(i), -step, step);
    if (dq != r.q(i) - previous(i)) limited = true;
    r.q(i) = previous(i) + dq;
  }
  if (limited) {
    r.q = clamp_to_limits(chain, r.q);
    measure(pose_error(target, forward_kinematics(chain, r.q)), r);
    r.converged = false;
  }
  return r;
}

}  // namespace ildvs::kinematics
