// What real detectors do wrong, injected into a detector's output (perception `faults:` config; the
// evaluation's trials): per-frame jitter of the box edges and of its aspect ratio, frames where the target is
// not detected, and occasional false positives of the target's class elsewhere in the image. Seeded, so a
// trial's fault sequence is reproducible. Pure code over the detection list.
#pragma once

#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "vision/detection.hpp"

namespace ildvs::vision {

struct DetectorFaults {
  double corner_jitter_px = 0.0;  // σ of the Gaussian noise on each box edge, px
  double aspect_jitter = 0.0;  // σ of a relative aspect change: width·(1 + a), height/(1 + a), centre kept
  double dropout_probability = 0.0;         // per frame: every detection is lost
  double false_positive_probability = 0.0;  // per frame: one extra detection of the target class appears
  std::uint64_t seed = 1;

  bool any() const {
    return corner_jitter_px > 0.0 || aspect_jitter > 0.0 || dropout_probability > 0.0 ||
           false_positive_probability > 0.0;
  }
};

// Probabilities in [0, 1], non-negative finite jitters, aspect jitter below 0.5.
bool is_valid(const DetectorFaults& faults);

class DetectorFaultInjector {
 public:
  explicit DetectorFaultInjector(const DetectorFaults& faults) : faults_(faults), rng_(faults.seed) {}

  // Applies one frame's faults in place. false_class: the class id a false positive carries (the target's);
  // the image size bounds the boxes (jittered boxes are clipped to it, as a detector's are).
  void apply(std::vector<Detection>& detections, int false_class, int image_width, int image_height);

  const DetectorFaults& faults() const { return faults_; }

 private:
  DetectorFaults faults_;
  Rng rng_;
};

}  // namespace ildvs::vision
