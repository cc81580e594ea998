// σ from a trained NODE: the controller's SigmaSource over node::NodeIntegrator (shared/node), with the end
// of the imitation handled (docs/design.md §3.5): the network is trained on τ ∈ [0, 1] and only extrapolates
// past it, so once τ reaches 1 the weight fades to zero over `end_fade_s` and the belief stops with it. The
// belief advances by weight·dt each period (a time warp), so σ = weight · (the NODE's rate) is exactly the
// belief's own motion and the orientation a controller tracks from the belief never drifts. Allocation-free
// after construction.
#pragma once

#include "control/sigma_source.hpp"
#include "control/sigma_weight.hpp"
#include "node/envelope.hpp"
#include "node/node_integrator.hpp"

namespace ildvs::control {

struct NodeSigmaParams {
  double end_fade_s =
      1.0;  // how long σ takes to fade out (once τ passes 1, or the belief leaves the envelope)
};

class NodeSigma final : public SigmaSource {
 public:
  NodeSigma(const node::NodeModel& model, const NodeSigmaParams& params = {})
      : integrator_(model), envelope_(model.envelope), weight_(params.end_fade_s) {}

  bool reset(const NodeFeatures& f0, const Pose& base_T_ee) noexcept override {
    weight_.reset();
    return integrator_.reset(f0, base_T_ee) == Status::ok;
  }

  SigmaSample step(double dt) noexcept override {
    SigmaSample out;
    const node::EnvelopeCheck where = node::check_envelope(envelope_, integrator_.state());
    out.outside_envelope = where.weight <= 0.0;  // beyond the range and its margin
    if (out.outside_envelope) describe(where, out.envelope_detail);
    const bool over = integrator_.tau() >= 1.0;
    out.weight = weight_.step(over || out.outside_envelope ? 0.0 : 1.0, dt);
    out.finished = over && out.weight == 0.0;
    if (out.weight > 0.0) {
      const node::NodeStep s = integrator_.step(out.weight * dt);
      out.ok = s.status == Status::ok;
      // The integrator reports the rate per second of warped time; per second of run time it is weight times
      // that.
      out.sigma_base = out.weight * s.sigma_base;
      out.belief = s.belief_base_T_ee;
    } else {
      out.ok = integrator_.ready();
      out.belief = integrator_.state_map().pose(integrator_.state());
    }
    out.belief_state = integrator_.state();
    out.phase = integrator_.tau();
    return out;
  }

 private:
  // "position z 71.3, 4.2 beyond [12.0, 67.1]": the value furthest out, its excess over the range and the
  // range, in state units (cm for positions).
  void describe(const node::EnvelopeCheck& c, FixedText<128>& text) const noexcept {
    static constexpr const char* kNames[node::kStateSize] = {"u_min", "v_min", "u_max", "v_max", "x",
                                                             "y",     "z",     "r_x",   "r_y",   "r_z"};
    const int i = c.dimension;
    text.append(node::to_string(c.block)).append(" ").append(kNames[i]).append(" ");
    text.append(integrator_.state()[i], 1).append(", ").append(c.excess, 1).append(" beyond [");
    text.append(envelope_.lower[i], 1).append(", ").append(envelope_.upper[i], 1).append("]");
  }

  node::NodeIntegrator integrator_;
  node::StateEnvelope envelope_;
  SigmaWeight weight_;
};

}  // namespace ildvs::control
