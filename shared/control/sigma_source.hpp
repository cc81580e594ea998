// The secondary task σ as the controller sees it: something that is reset from the measured state when
// servoing starts and then advances one control period at a time. The NODE (node_sigma.hpp) is the real one;
// the DVS scheme uses none. Called from the RT thread: implementations must not allocate, lock or block.
#pragma once

#include "control/fixed_text.hpp"
#include "core/types.hpp"

namespace ildvs::control {

struct SigmaSample {
  Twist sigma_base = Twist::Zero();  // end-effector base twist, m/s and rad/s, weight already applied
  Pose belief;                       // where the source believes the end effector is
  Eigen::Matrix<double, 10, 1> belief_state =
      Eigen::Matrix<double, 10, 1>::Zero();  // NODE state x (docs/design.md §3.5)
  double phase = 0.0;                        // normalised time τ of the belief
  // How much of the imitation is let through, in [0, 1]: 1 while the belief follows the demonstrations; it
  // fades smoothly to 0 once τ passes 1 (the imitation is over) and while the belief is outside what the
  // demonstrations cover. The belief itself advances at this rate, so it stops where σ stops.
  double weight = 1.0;
  bool finished = false;           // τ ≥ 1 and the weight has reached 0: σ will stay zero
  bool outside_envelope = false;   // the belief has left the demonstrations' envelope
  FixedText<128> envelope_detail;  // which value left it and by how much (empty inside)
  bool ok = false;
};

class SigmaSource {
 public:
  virtual ~SigmaSource() = default;
  // From the measured features f₀ (NODE units: 100·(u_min/W, v_min/H, u_max/W, v_max/H)) and pose; false when
  // the source cannot start from there.
  virtual bool reset(const NodeFeatures& f0, const Pose& base_T_ee) noexcept = 0;
  // Advances by dt seconds and returns σ for this period.
  virtual SigmaSample step(double dt) noexcept = 0;
};

}  // namespace ildvs::control
