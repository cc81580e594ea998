#include "vision/detector_faults.hpp"

#include <algorithm>
#include <cmath>

namespace ildvs::vision {

bool is_valid(const DetectorFaults& f) {
  const auto probability = [](double p) { return std::isfinite(p) && p >= 0.0 && p <= 1.0; };
  return std::isfinite(f.corner_jitter_px) && f.corner_jitter_px >= 0.0 && std::isfinite(f.aspect_jitter) &&
         f.aspect_jitter >= 0.0 && f.aspect_jitter < 0.5 && probability(f.dropout_probability) &&
         probability(f.false_positive_probability);
}

void DetectorFaultInjector::apply(std::vector<Detection>& detections, int false_class, int w, int h) {
  // Every frame draws the same number of random values whatever happens, so one fault does not shift the
  // stream of the others (a trial with dropouts keeps the jitter sequence of one without).
  const bool drop = rng_.chance(faults_.dropout_probability);
  const bool false_positive = rng_.chance(faults_.false_positive_probability);
  const double fp_u = rng_.uniform(), fp_v = rng_.uniform(), fp_side = rng_.uniform(40.0, 200.0);
  const auto conf = static_cast<float>(rng_.uniform(0.5, 1.0));
  const auto clip = [w, h](Box b) {
    return Box{std::clamp(b.u_min, 0.0, double(w)), std::clamp(b.v_min, 0.0, double(h)),
               std::clamp(b.u_max, 0.0, double(w)), std::clamp(b.v_max, 0.0, double(h))};
  };
  for (Detection& d : detections) {
    const double a = faults_.aspect_jitter * rng_.normal();
    const double uc = 0.5 * (d.box.u_min + d.box.u_max), vc = 0.5 * (d.box.v_min + d.box.v_max);
    const double hw = 0.5 * d.box.width() * (1.0 + a), hh = 0.5 * d.box.height() / (1.0 + a);
    Box b{uc - hw, vc - hh, uc + hw, vc + hh};
    b.u_min += faults_.corner_jitter_px * rng_.normal();
    b.v_min += faults_.corner_jitter_px * rng_.normal();
    b.u_max += faults_.corner_jitter_px * rng_.normal();
    b.v_max += faults_.corner_jitter_px * rng_.normal();
    b = clip(b);
    // A jitter larger than a tiny box keeps the box as it was rather than inverting it.
    if (b.width() > 1.0 && b.height() > 1.0) d.box = b;
  }
  if (drop) detections.clear();
  if (false_positive) {
    const double u = fp_u * (w - fp_side), v = fp_v * (h - fp_side);
    detections.push_back({clip({u, v, u + fp_side, v + fp_side}), false_class, conf});
  }
}

}  // namespace ildvs::vision
