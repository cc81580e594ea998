#include "sim/least_squares.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

namespace ildvs::sim {
Eigen::MatrixXd central_difference_jacobian(const ResidualFunction& r, const Eigen::VectorXd& x,
                                            const Eigen::VectorXd& scale, Eigen::Index rows) {
  Eigen::MatrixXd j(rows, x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double h = 1e-6 * scale[i];
    Eigen::VectorXd plus = x, minus = x;
    plus[i] += h;
    minus[i] -= h;
    j.col(i) = (r(plus) - r(minus)) / (2.0 * h);
  }
  return j;
}

LeastSquaresResult levenberg_marquardt(const ResidualFunction& r, const Eigen::VectorXd& x0,
                                       const Eigen::VectorXd& scale, const LeastSquaresOptions& options) {
  const JacobianFunction differences = [&](const Eigen::VectorXd& x, const Eigen::VectorXd& res) {
    return central_difference_jacobian(r, x, scale, res.size());
  };
  return levenberg_marquardt(r, differences, x0, scale, options);
}

LeastSquaresResult levenberg_marquardt(const ResidualFunction& r, const JacobianFunction& jacobian,
                                       const Eigen::VectorXd& x0, const Eigen::VectorXd& scale,
                                       const LeastSquaresOptions& options) {
  if (scale.size() != x0.size() || !(scale.array() > 0.0).all())
    throw std::invalid_argument("levenberg_marquardt: scale must be positive, one per parameter");
  LeastSquaresResult out;
  out.x = x0;
  Eigen::VectorXd res = r(out.x);
  if (!res.allFinite()) throw std::invalid_argument("levenberg_marquardt: non-finite residual at x0");
  out.cost = 0.5 * res.squaredNorm();
  double mu = options.initial_damping;
  for (out.iterations = 0; out.iterations < options.max_iterations; ++out.iterations) {
    const Eigen::MatrixXd j = jacobian(out.x, res);
    const Eigen::MatrixXd jtj = j.transpose() * j;
    const Eigen::VectorXd g = j.transpose() * res;
    bool accepted = false;
    // Raise the damping until a step lowers the cost; past 1e12 no descent direction is left.
    while (mu < 1e12) {
      Eigen::MatrixXd a = jtj;
      a.diagonal() += mu * (jtj.diagonal().array().max(1e-12)).matrix();
      const Eigen::VectorXd step = a.ldlt().solve(-g);
      const Eigen::VectorXd candidate = out.x + step;
      const Eigen::VectorXd cand_res = r(candidate);
      const double cand_cost = 0.5 * cand_res.squaredNorm();
      if (step.allFinite() && cand_res.allFinite() && cand_cost < out.cost) {
        const double decrease = (out.cost - cand_cost) / std::max(out.cost, 1e-300);
        const bool tiny_step = ((step.array() / scale.array()).abs() < options.step_tolerance).all();
        out.x = candidate;
        res = cand_res;
        out.cost = cand_cost;
        mu = std::max(mu / 3.0, 1e-12);
        accepted = true;
        if (decrease < options.relative_tolerance || tiny_step) {
          out.converged = true;
          ++out.iterations;
          return out;
        }
        break;
      }
      mu *= 4.0;
    }
    if (!accepted) {
      out.converged = true;  // a (local) minimum to the precision of the Jacobian
      return out;
    }
  }
  return out;
}

}  // namespace ildvs::sim
