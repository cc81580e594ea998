// Adam (Kingma & Ba), in PyTorch's formulation so the two trainers take the same steps:
//   m ← β₁m + (1−β₁)g,  v ← β₂v + (1−β₂)g²,  θ ← θ − (lr/(1−β₁ᵗ)) · m / (√v/√(1−β₂ᵗ) + ε).
#pragma once

#include <cstddef>
#include <vector>

namespace ildvs::node_train {

struct AdamOptions {
  double learning_rate = 5e-4;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

class Adam {
 public:
  Adam(std::size_t parameter_count, AdamOptions options);

  // Advances the step counter; call once per iteration before update(). The step uses the options' learning
  // rate times `learning_rate_scale` (a schedule; 1 in PyTorch's plain Adam).
  void begin_step(double learning_rate_scale = 1.0);
  // Updates parameters [begin, end) from their gradients; disjoint ranges may be updated from different
  // threads.
  void update(float* params, const float* gradient, std::size_t begin, std::size_t end);

  long step() const { return t_; }

 private:
  AdamOptions o_;
  std::vector<float> m_, v_;
  long t_ = 0;
  float step_size_ = 0.0f;
  float bias2_sqrt_ = 1.0f;
};

}  // namespace ildvs::node_train
