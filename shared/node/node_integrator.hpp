// Run-time NODE inference: the open-loop belief of IL-DVS (docs/design.md §3.5). Initialised from the
// measured features and end-effector pose, it integrates dx/dτ = n_θ(x) with the model's method and returns,
// every control period, the secondary task σ as an end-effector base twist in SI units together with the
// belief it leads to.
//
// Real-time use: construct once (this allocates every buffer); reset() and step() allocate nothing, take no
// lock, do no I/O and never throw. A NaN or Inf never leaves step(): such a step reports a Status and a zero
// twist and keeps the previous belief.
#pragma once

#include "core/types.hpp"
#include "node/mlp.hpp"
#include "node/model.hpp"
#include "node/state_map.hpp"

namespace ildvs::node {

struct NodeStep {
  Status status = Status::ok;
  // σ over the step just taken: the end-effector base twist (m/s, rad/s) that carries the belief pose before
  // the step to the belief pose after it. Linear part: the belief's mean velocity. Angular part: ω_base =
  // R·J_r(2ρ)·2ρ̇ with ρ̇ the step's mean rate, evaluated at the step's midpoint, so integrating σ over the
  // step reproduces the belief rotation to third order in the step (the test checks a whole 1 kHz rollout to
  // 1e-4).
  Twist sigma_base = Twist::Zero();
  Pose belief_base_T_ee;  // the belief pose after the step, metres
  NodeFeatures belief_features = NodeFeatures::Zero();
  double tau = 0.0;  // normalised time; the demonstrations span [0, 1]
};

class NodeIntegrator {
 public:
  // At most this many integration steps per call: a period longer than kMaxSubsteps training steps is
  // refused.
  static constexpr int kMaxSubsteps = 64;

  explicit NodeIntegrator(const NodeModel& model);
  // With another state map (e.g. a demonstration's own goal orientation for per-demo-goal models).
  NodeIntegrator(const NodeModel& model, const StateMap& state_map);

  // Starts the belief at the measured features and pose; τ = 0. NaN/Inf input gives non_finite_input, a
  // quaternion far from unit norm invalid_parameters; either way the belief is left as it was.
  Status reset(const NodeFeatures& f0, const Pose& base_T_ee_measured) noexcept;
  Status reset_state(const StateVector& x0) noexcept;

  // Advances the belief by dt seconds of run time, i.e. τ by dt·f_demo/(T−1), in ceil(Δτ/Δτ_train) equal
  // steps of at most the training step. dt must be positive and at most kMaxSubsteps demonstration periods.
  NodeStep step(double dt) noexcept;

  // dx/dτ = n_θ(x) at x, in state units per unit τ.
  const StateVector& rate(const StateVector& x) noexcept;

  bool ready() const { return ready_; }
  const StateVector& state() const { return x_; }
  double tau() const { return tau_; }
  const StateMap& state_map() const { return map_; }
  OdeMethod method() const { return method_; }
  double tau_per_second() const { return tau_per_second_; }
  double tau_step() const { return tau_step_; }

 private:
  void advance(double h) noexcept;  // one step of the model's method

  MlpEvaluator network_;
  StateMap map_;
  OdeMethod method_;
  double tau_per_second_;
  double tau_step_;
  Eigen::VectorXf input_;
  StateVector rate_ = StateVector::Zero();
  StateVector x_ = StateVector::Zero();
  StateVector k1_, k2_, k3_, k4_;
  double tau_ = 0.0;
  bool ready_ = false;
};

}  // namespace ildvs::node
