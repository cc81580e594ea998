#include "node/node_integrator.hpp"

#include <cmath>

namespace ildvs::node {

NodeIntegrator::NodeIntegrator(const NodeModel& model) : NodeIntegrator(model, model.state) {}

NodeIntegrator::NodeIntegrator(const NodeModel& model, const StateMap& state_map)
    : network_(model.network),
      map_(state_map),
      method_(model.method),
      tau_per_second_(model.tau_per_second()),
      tau_step_(model.tau_step()),
      input_(Eigen::VectorXf::Zero(kStateSize)) {
  if (model.network.input_size() != kStateSize || model.network.output_size() != kStateSize) {
    throw std::invalid_argument("NODE network must map " + std::to_string(kStateSize) + " values to " +
                                std::to_string(kStateSize) + ", has " +
                                describe_sizes(model.network.sizes()));
  }
}

Status NodeIntegrator::reset(const NodeFeatures& f0, const Pose& base_T_ee) noexcept {
  if (!f0.allFinite() || !base_T_ee.position.allFinite() || !base_T_ee.orientation.coeffs().allFinite()) {
    return Status::non_finite_input;
  }
  const double norm = base_T_ee.orientation.norm();
  if (!(std::abs(norm - 1.0) < 1e-3)) return Status::invalid_parameters;
  Pose pose = base_T_ee;
  pose.orientation.normalize();
  return reset_state(map_.to_state(f0, pose));
}

Status NodeIntegrator::reset_state(const StateVector& x0) noexcept {
  if (!x0.allFinite()) return Status::non_finite_input;
  x_ = x0;
  tau_ = 0.0;
  ready_ = true;
  return Status::ok;
}

const StateVector& NodeIntegrator::rate(const StateVector& x) noexcept {
  input_ = x.cast<float>();
  rate_ = network_(input_).cast<double>();
  return rate_;
}

void NodeIntegrator::advance(double h) noexcept {
  if (method_ == OdeMethod::euler) {
    x_ += h * rate(x_);
    return;
  }
  k1_ = rate(x_);
  k2_ = rate(x_ + 0.5 * h * k1_);
  k3_ = rate(x_ + 0.5 * h * k2_);
  k4_ = rate(x_ + h * k3_);
  x_ += (h / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
}

NodeStep NodeIntegrator::step(double dt) noexcept {
  NodeStep out;
  const double dtau = dt * tau_per_second_;
  // The small relative slack keeps a period of exactly one demonstration sample at one step despite rounding.
  const double substeps = std::ceil(dtau / tau_step_ * (1.0 - 1e-9));
  if (!ready_ || !std::isfinite(dt) || !(dt > 0.0) || !(substeps <= kMaxSubsteps)) {
    out.status = ready_ && !std::isfinite(dt) ? Status::non_finite_input : Status::invalid_parameters;
  } else {
    const StateVector before = x_;
    const int n = std::max(1, static_cast<int>(substeps));
    for (int i = 0; i < n; ++i)
      advance(dtau / n);
    if (!x_.allFinite()) {
      x_ = before;
      out.status = Status::non_finite_output;
    } else {
      tau_ += dtau;
      const StateVector midpoint = 0.5 * (before + x_);
      out.sigma_base = map_.base_twist(midpoint, (x_ - before) / dt);
      if (!out.sigma_base.allFinite()) {
        out.sigma_base.setZero();
        out.status = Status::non_finite_output;
      }
    }
  }
  out.belief_base_T_ee = map_.pose(x_);
  out.belief_features = map_.features(x_);
  out.tau = tau_;
  return out;
}

}  // namespace ildvs::node
