// σ from a trained NODE: the controller's SigmaSource over node::NodeIntegrator (shared/node).
// Allocation-free after construction, like the integrator.
#pragma once

#include "control/sigma_source.hpp"
#include "node/node_integrator.hpp"

namespace ildvs::control {

class NodeSigma final : public SigmaSource {
 public:
  explicit NodeSigma(const node::NodeModel& model) : integrator_(model) {}

  bool reset(const NodeFeatures& f0, const Pose& base_T_ee) noexcept override {
    return integrator_.reset(f0, base_T_ee) == Status::ok;
  }

  SigmaSample step(double dt) noexcept override {
    const node::NodeStep s = integrator_.step(dt);
    SigmaSample out;
    out.ok = s.status == Status::ok;
    out.sigma_base = s.sigma_base;
    out.belief = s.belief_base_T_ee;
    out.belief_state = integrator_.state();
    out.phase = s.tau;
    return out;
  }

 private:
  node::NodeIntegrator integrator_;
};

}  // namespace ildvs::control
