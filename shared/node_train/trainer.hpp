// The NODE trainer (docs/design.md §3.5, issue 3): each iteration one random start t₀ shared by all
// demonstrations, a segment of T_s samples, fixed-step Euler or RK4 over Δτ = 1/(T − 1), loss ½Σ‖x − x̂‖², its
// exact gradient, Adam. float32 like the paper. Reproducible: the same data, options, seed and thread count
// give the same model bytes.
//
// Threads split the demonstrations (thread i always takes the same ones) and their gradients are summed in
// thread order, so results depend on the thread count but on nothing else.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "node/model.hpp"
#include "node_train/demo_envelope.hpp"
#include "node_train/preprocess.hpp"

namespace ildvs::node_train {

// Noise augmentation (issue 11): every segment starts off its demonstration by an offset drawn uniformly in
// [−a, a] for each state dimension, a per block as given here; the targets stay the demonstration's samples,
// so the network learns to bring a perturbed state back. All zero: the authors' recipe.
struct StartNoise {
  double features = 0.0;         // NODE feature units
  double position_cm = 0.0;      // per axis
  double orientation_deg = 0.0;  // per component of r, as the angle of a rotation about that axis
  bool any() const { return features > 0.0 || position_cm > 0.0 || orientation_deg > 0.0; }
};

struct TrainOptions {
  std::vector<int> hidden{256, 256};  // hidden widths; the network is 10 → hidden… → 10
  node::OdeMethod method = node::OdeMethod::euler;
  int segment_length = 30;  // T_s samples per segment (≥ 2, ≤ T)
  std::uint64_t iterations = 20000;
  double learning_rate = 5e-4;
  // The learning rate falls linearly to zero over this share of the iterations at the end (0: constant, the
  // authors' recipe): the model is then the end of a settling descent rather than one sample of Adam's
  // jitter.
  double lr_decay = 0.5;
  std::uint64_t seed = 200;
  int threads = 2;  // capped at the number of demonstrations
  StartNoise start_noise{5.0, 2.0, 3.75};
  // Samples of each demonstration's final state appended to it for training: segments that reach past the
  // end then teach that the goal is at rest (with noise: that it attracts). 0: the authors' recipe.
  int goal_hold = 100;
  EnvelopeMargins envelope;  // margins of the model's state envelope beyond the demonstrations' range
};

struct TrainResult {
  node::NodeModel model;
  std::vector<float> loss;  // the training loss of every iteration (its random segment)
  double seconds = 0.0;     // wall time of the iterations (not stored in the model, which stays reproducible)
};

// Called after every iteration from the training thread with (iterations done, that iteration's loss, the
// network as it is now: for checkpoints and evaluation during training).
using TrainProgress = std::function<void(std::uint64_t, double, const node::MlpParams<float>&)>;

// Throws std::invalid_argument for options that do not fit the data.
TrainResult train(const TrainingData& data, const TrainOptions& options, const TrainProgress& progress = {});

// The untrained network the trainer starts from: weights and biases uniform in ±1/√fan_in (PyTorch's Linear
// default), drawn from Rng(seed) layer by layer, W before b.
node::MlpParams<float> initial_network(const TrainOptions& options);

// The training loss averaged over every segment start t₀ = 0 … T − T_s (all demonstrations at once, as one
// iteration sees them): the figure of merit that does not depend on which starts an iteration happened to
// draw.
double mean_segment_loss(const node::MlpParams<float>& network, const TrainingData& data, int segment_length,
                         node::OdeMethod method, int threads = 1);

// Wraps a trained network with everything the run time needs from the data (scales, goal, time, s*, the
// state envelope).
node::NodeModel make_model(const node::MlpParams<float>& network, const TrainingData& data,
                           const TrainOptions& options);

}  // namespace ildvs::node_train
