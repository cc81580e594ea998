// Synthetic NODE models for unit tests: a small network with reproducible pseudo-random weights that moves
// the state by tens of centimetres and degrees over τ ∈ [0, 1], so unit and time-scale mistakes show.
#pragma once

#include <cstdint>

#include "core/so3.hpp"
#include "node/model.hpp"

namespace ildvs::node::testing {

// A 64-bit LCG (Knuth's MMIX constants): the same numbers on every platform, unlike std:: distributions.
class TestRng {
 public:
  explicit TestRng(std::uint64_t seed) : s_(seed) {}
  double uniform(double lo, double hi) {
    s_ = s_ * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(s_ >> 11) * 0x1.0p-53;
  }

 private:
  std::uint64_t s_;
};

inline NodeModel make_test_model(std::uint64_t seed = 1, int hidden = 32, double output_scale = 1.0) {
  NodeModel m;
  m.network = MlpParams<float>({kStateSize, hidden, hidden, kStateSize});
  TestRng rng(seed);
  for (int l = 0; l < m.network.layer_count(); ++l) {
    const double bound = 1.0 / std::sqrt(static_cast<double>(m.network.sizes()[l]));
    auto w = m.network.weight(l);
    for (Eigen::Index i = 0; i < w.size(); ++i)
      w.data()[i] = static_cast<float>(rng.uniform(-bound, bound));
    auto b = m.network.bias(l);
    for (Eigen::Index i = 0; i < b.size(); ++i)
      b[i] = static_cast<float>(rng.uniform(-bound, bound));
  }
  m.network.weight(2) *= static_cast<float>(output_scale);
  m.network.bias(2) *= static_cast<float>(output_scale);
  m.state.goal = from_rotation_vector(Eigen::Vector3d(0.3, -1.2, 0.5));
  m.desired_box_px = {250.0, 180.0, 390.0, 320.0};
  m.training.dataset = "synthetic";
  m.training.iterations = 7;
  m.training.seed = seed;
  return m;
}

// A plausible measured start: features of a box in a 640×480 image and a pose 60° from the goal.
inline Pose test_start_pose() {
  return {Eigen::Vector3d(0.42, -0.31, 0.25), from_rotation_vector(Eigen::Vector3d(0.2, 0.9, -0.4))};
}
inline NodeFeatures test_start_features() {
  return {45.0, 55.0, 75.0, 95.0};
}

}  // namespace ildvs::node::testing
