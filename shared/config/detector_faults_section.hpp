// The injected detector faults as a config section (perception's `faults:`, the evaluation's
// `detector_faults:`): the same keys, ranges and defaults (vision::DetectorFaults's) wherever they appear.
//   corner_jitter_px, aspect_jitter, dropout_probability, false_positive_probability[, seed]
#pragma once

#include <yaml-cpp/yaml.h>

#include "config/yaml_config.hpp"
#include "vision/detector_faults.hpp"

namespace ildvs::config {

// with_seed: the section has a `seed` (perception's; the evaluation seeds each trial itself).
vision::DetectorFaults read_detector_faults(const Node& faults, bool with_seed);
// The section's map, as read_detector_faults reads it back.
void emit_detector_faults(YAML::Emitter& out, const vision::DetectorFaults& faults, bool with_seed);

}  // namespace ildvs::config
