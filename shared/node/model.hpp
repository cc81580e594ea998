// A trained NODE: the network plus everything needed to use it without guessing (docs/design.md §4.3):
// scales, image size, demonstration rate and length (the time scaling), goal orientation q_g, desired box s*,
// and how it was trained.
//
// File format (version 2, little-endian, described in docs/node.md): magic "ILDVSNOD", version, total byte
// count, header fields, the demonstrations' state envelope, training metadata, the float32 parameters in
// MlpParams order, CRC-32 of everything before it. Version 1 files (no envelope) are refused with a message
// saying to retrain.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/box_features.hpp"
#include "node/envelope.hpp"
#include "node/mlp.hpp"
#include "node/state_map.hpp"

namespace ildvs::node {

// Fixed-step integration of dx/dτ = n_θ(x).
enum class OdeMethod : std::uint32_t { euler = 0, rk4 = 1 };

// Which orientation r = 0 means: one goal per task (the mean of the demos' final orientations) or, as in the
// authors' code, each demonstration's own last orientation.
enum class GoalMode : std::uint32_t { task_mean = 0, per_demo = 1 };

std::string to_string(OdeMethod m);
std::string to_string(GoalMode m);

// How the model was made; informative, except that demo_goals (per-demo mode) lets evaluation tools map each
// demonstration with the goal it was trained with. No wall times: the same training gives the same bytes.
struct NodeTrainingInfo {
  std::string dataset;  // the demonstration file's name
  GoalMode goal_mode = GoalMode::task_mean;
  std::vector<Eigen::Quaterniond> demo_goals;  // per-demo mode: one per demonstration; empty otherwise
  std::uint64_t seed = 0;
  std::uint64_t iterations = 0;
  std::uint32_t segment_length = 0;
  std::uint32_t threads = 0;
  double learning_rate = 0.0;
  double lr_decay = 0.0;  // share of the iterations over which the learning rate fell to 0 at the end
  // Noise augmentation of the segment starts (amplitudes: feature units, cm, degrees) and the samples of
  // the final state appended to each demonstration; all zero for the authors' recipe.
  double noise_features = 0.0;
  double noise_position_cm = 0.0;
  double noise_orientation_deg = 0.0;
  std::uint32_t goal_hold = 0;
  double initial_loss = 0.0;  // mean segment loss over all starts, untrained network
  double final_loss = 0.0;    // the same after training
};

struct NodeModel {
  MlpParams<float> network;  // kStateSize → hidden… → kStateSize, ReLU hidden layers, linear output
  OdeMethod method = OdeMethod::euler;
  double feature_scale = 100.0;  // must match core's node_features (100)
  StateMap state;                // position and orientation scales, goal q_g
  double image_width = 640.0;    // pixels
  double image_height = 480.0;
  double demo_rate_hz = 40.0;        // f_demo
  std::uint32_t demo_samples = 500;  // T
  Box desired_box_px;                // s*: the mean squared final box of the demonstrations
  // The states the demonstrations cover, with margins, in this model's state map (goal q_g): for fading σ
  // out when the belief leaves them (check_envelope). Default: unbounded.
  StateEnvelope envelope;
  NodeTrainingInfo training;

  double tau_step() const { return 1.0 / (demo_samples - 1.0); }                 // training Δτ
  double tau_per_second() const { return demo_rate_hz / (demo_samples - 1.0); }  // dτ/dt at run time
};

// A model file that cannot be used. The message names the file and what is wrong (truncated, magic, version,
// sizes, checksum, a value out of range).
class ModelFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint32_t kModelFormatVersion = 2;

// Serialises the model. Throws std::invalid_argument when the model itself is inconsistent (it could not be
// read back).
std::vector<std::uint8_t> encode_model(const NodeModel& model);
// Parses and validates; `source` names the bytes in error messages (usually the path).
NodeModel decode_model(std::span<const std::uint8_t> bytes, const std::string& source);

void save_model(const NodeModel& model,
                const std::string& path);       // throws std::runtime_error naming the path
NodeModel load_model(const std::string& path);  // throws ModelFormatError

// A few human-readable lines: sizes, method, goal, time scaling, training metadata, envelope.
std::string describe(const NodeModel& model);
// One line: the envelope's bounds per block and its margins (or "unbounded").
std::string describe_envelope(const StateEnvelope& envelope);

// CRC-32 (IEEE 802.3, as zlib's crc32) of the bytes.
std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace ildvs::node
