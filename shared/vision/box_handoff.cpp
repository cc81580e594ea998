#include "vision/box_handoff.hpp"

#include <cmath>

namespace ildvs::vision {

HandoffVerdict judge(const std::optional<Box>& tracked, const Box& detected, const HandoffParams& params) {
  if (!tracked) return HandoffVerdict::anchor;
  return iou(*tracked, detected) >= params.min_iou ? HandoffVerdict::agree : HandoffVerdict::disagree;
}

bool may_coast(int frames_since_anchor, const HandoffParams& params) {
  return frames_since_anchor <= params.max_coast_frames;
}

double centre_drift_px(const Box& a, const Box& b) {
  const double du = 0.5 * ((a.u_min + a.u_max) - (b.u_min + b.u_max));
  const double dv = 0.5 * ((a.v_min + a.v_max) - (b.v_min + b.v_max));
  return std::hypot(du, dv);
}

}  // namespace ildvs::vision
