// A small Levenberg–Marquardt solver for offline fits (the simulated scene from demonstrations): dense, with
// a central-difference Jacobian, Marquardt's diagonal scaling and a damping factor adapted per step. Not for
// the control loop (it allocates).
#pragma once

#include <Eigen/Core>
#include <functional>

namespace ildvs::sim {

using ResidualFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;
// The Jacobian of r at x given r(x), for problems whose structure makes a better one than plain central
// differences over every residual (the scene fit: an object's parameters move only its own task's boxes).
using JacobianFunction = std::function<Eigen::MatrixXd(const Eigen::VectorXd& x, const Eigen::VectorXd& r)>;

struct LeastSquaresOptions {
  int max_iterations = 200;
  double initial_damping = 1e-3;      // μ relative to diag(JᵀJ)
  double relative_tolerance = 1e-10;  // stop when an accepted step lowers the cost by less than this fraction
  double step_tolerance = 1e-12;      // ... or moves every parameter by less than this times its scale
};

struct LeastSquaresResult {
  Eigen::VectorXd x;
  double cost = 0.0;  // ½‖r(x)‖²
  int iterations = 0;
  bool converged = false;  // a tolerance was met (false: max_iterations or no descent possible)
};

// Minimises ½‖r(x)‖² from x0. `scale` gives each parameter's typical magnitude (finite-difference steps are
// 1e-6 of it; the step tolerance is relative to it). r must return the same number of residuals for every x,
// all finite (use a large finite penalty where r is undefined).
LeastSquaresResult levenberg_marquardt(const ResidualFunction& r, const Eigen::VectorXd& x0,
                                       const Eigen::VectorXd& scale, const LeastSquaresOptions& options = {});
// The same with the caller's Jacobian.
LeastSquaresResult levenberg_marquardt(const ResidualFunction& r, const JacobianFunction& jacobian,
                                       const Eigen::VectorXd& x0, const Eigen::VectorXd& scale,
                                       const LeastSquaresOptions& options = {});

// Central differences of r at x, step 1e-6·scale per parameter.
Eigen::MatrixXd central_difference_jacobian(const ResidualFunction& r, const Eigen::VectorXd& x,
                                            const Eigen::VectorXd& scale, Eigen::Index rows);

}  // namespace ildvs::sim
