// The NODE trainer (DESIGN §3.5, issue 3): each iteration one random start t₀ shared by all demonstrations, a
// segment of T_s samples, fixed-step Euler or RK4 over Δτ = 1/(T − 1), loss ½Σ‖x − x̂‖², its exact gradient,
// Adam. float32 like the paper. Reproducible: the same data, options, seed and thread count give the same
// model bytes.
//
// Threads split the demonstrations (thread i always takes the same ones) and their gradients are summed in
// thread order, so results depend on the thread count but on nothing else.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "node/model.hpp"
#include "node_train/preprocess.hpp"

namespace ildvs::node {

struct TrainOptions {
  std::vector<int> hidden{256, 256};  // hidden widths; the network is 10 → hidden… → 10
  OdeMethod method = OdeMethod::euler;
  int segment_length = 30;  // T_s samples per segment (≥ 2, ≤ T)
  std::uint64_t iterations = 20000;
  double learning_rate = 5e-4;
  std::uint64_t seed = 200;
  int threads = 2;  // capped at the number of demonstrations
};

struct TrainResult {
  NodeModel model;
  std::vector<float> loss;  // the training loss of every iteration (its random segment)
  double seconds = 0.0;     // wall time of the iterations (not stored in the model, which stays reproducible)
};

// Called after every iteration from the training thread with (iterations done, that iteration's loss, the
// network as it is now: for checkpoints and evaluation during training).
using TrainProgress = std::function<void(std::uint64_t, double, const MlpParams<float>&)>;

// Throws std::invalid_argument for options that do not fit the data.
TrainResult train(const TrainingData& data, const TrainOptions& options, const TrainProgress& progress = {});

// The untrained network the trainer starts from: weights and biases uniform in ±1/√fan_in (PyTorch's Linear
// default), drawn from Rng(seed) layer by layer, W before b.
MlpParams<float> initial_network(const TrainOptions& options);

// The training loss averaged over every segment start t₀ = 0 … T − T_s (all demonstrations at once, as one
// iteration sees them): the figure of merit that does not depend on which starts an iteration happened to
// draw.
double mean_segment_loss(const MlpParams<float>& network, const TrainingData& data, int segment_length,
                         OdeMethod method, int threads = 1);

// Wraps a trained network with everything the run time needs from the data (scales, goal, time, s*).
NodeModel make_model(const MlpParams<float>& network, const TrainingData& data, const TrainOptions& options);

}  // namespace ildvs::node
