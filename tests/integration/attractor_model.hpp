// A hand-built NODE for the integration tests: its flow is exactly the linear attractor dx/dτ = −k (x − x*)
// towards a goal state x* (goal box, goal position, goal orientation q_g), written as a ReLU network
// (z = relu(z) − relu(−z)) and saved with the real model codec. It stands in for a trained model: the daemon
// loads it through the same file, integrator and σ path, and σ carries the end effector towards the goal pose
// (orientation included, which the box features alone cannot give).
#pragma once

#include "core/box_features.hpp"
#include "node/model.hpp"

namespace ildvs::test {

inline node::NodeModel attractor_model(const Box& goal_box, const Pose& goal, double k_per_tau) {
  using node::kStateSize;
  node::NodeModel m;
  m.network = node::MlpParams<float>({kStateSize, 2 * kStateSize, 2 * kStateSize, kStateSize});
  m.state.goal = goal.orientation;
  m.desired_box_px = goal_box;
  m.image_width = 640;
  m.image_height = 480;
  node::StateVector x_goal = m.state.to_state(node_features(goal_box, 640, 480), goal);
  // Layer 0: h = relu([x − x*; x* − x]).
  auto w0 = m.network.weight(0);
  auto b0 = m.network.bias(0);
  for (int i = 0; i < kStateSize; ++i) {
    w0(i, i) = 1.0f;
    w0(kStateSize + i, i) = -1.0f;
    b0[i] = static_cast<float>(-x_goal[i]);
    b0[kStateSize + i] = static_cast<float>(x_goal[i]);
  }
  // Layer 1: identity (the inputs are already ≥ 0, so the ReLU keeps them).
  auto w1 = m.network.weight(1);
  for (int i = 0; i < 2 * kStateSize; ++i)
    w1(i, i) = 1.0f;
  // Output: −k (h⁺ − h⁻) = −k (x − x*).
  auto w2 = m.network.weight(2);
  for (int i = 0; i < kStateSize; ++i) {
    w2(i, i) = static_cast<float>(-k_per_tau);
    w2(i, kStateSize + i) = static_cast<float>(k_per_tau);
  }
  m.training.dataset = "analytic linear attractor (integration test)";
  return m;
}

}  // namespace ildvs::test
