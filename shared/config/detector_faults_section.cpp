#include "config/detector_faults_section.hpp"

namespace ildvs::config {

// The seed is written as a YAML integer, which the reader takes as an int.
constexpr int kMaxSeed = 2147483647;

vision::DetectorFaults read_detector_faults(const Node& f, bool with_seed) {
  vision::DetectorFaults d;
  d.corner_jitter_px = f.number_or("corner_jitter_px", d.corner_jitter_px, 0.0, 100.0);
  d.aspect_jitter = f.number_or("aspect_jitter", d.aspect_jitter, 0.0, 0.49);
  d.dropout_probability = f.number_or("dropout_probability", d.dropout_probability, 0.0, 1.0);
  d.false_positive_probability =
      f.number_or("false_positive_probability", d.false_positive_probability, 0.0, 1.0);
  if (with_seed) {
    d.seed = static_cast<std::uint64_t>(f.integer_or("seed", static_cast<int>(d.seed), 0, kMaxSeed));
  }
  return d;
}

void emit_detector_faults(YAML::Emitter& out, const vision::DetectorFaults& d, bool with_seed) {
  out << YAML::BeginMap << YAML::Key << "corner_jitter_px" << YAML::Value << d.corner_jitter_px << YAML::Key
      << "aspect_jitter" << YAML::Value << d.aspect_jitter << YAML::Key << "dropout_probability"
      << YAML::Value << d.dropout_probability << YAML::Key << "false_positive_probability" << YAML::Value
      << d.false_positive_probability;
  if (with_seed) out << YAML::Key << "seed" << YAML::Value << d.seed;
  out << YAML::EndMap;
}

}  // namespace ildvs::config
