// The state envelope of a model (node/envelope.hpp) from its training data: every sample of every
// demonstration, in the model's state map, plus margins given in physical units (issue 11).
#pragma once

#include "node/envelope.hpp"
#include "node_train/preprocess.hpp"

namespace ildvs::node_train {

// How far beyond the demonstrations' range σ fades to zero, per block.
struct EnvelopeMargins {
  double features = 25.0;         // NODE feature units (% of the image width or height)
  double position_cm = 10.0;      // per position axis
  double orientation_deg = 20.0;  // a rotation of this angle about one axis of r
};

// Throws std::invalid_argument for a non-positive or non-finite margin, or data without samples.
node::StateEnvelope demo_envelope(const TrainingData& data, const EnvelopeMargins& margins);

}  // namespace ildvs::node_train
