#include "vision/nms.hpp"

#include <algorithm>

namespace ildvs::vision {

double iou(const Box& a, const Box& b) {
  if (!is_valid(a) || !is_valid(b)) return 0.0;
  const double w = std::min(a.u_max, b.u_max) - std::max(a.u_min, b.u_min);
  const double h = std::min(a.v_max, b.v_max) - std::max(a.v_min, b.v_min);
  if (w <= 0.0 || h <= 0.0) return 0.0;
  const double inter = w * h;
  return inter / (a.width() * a.height() + b.width() * b.height() - inter);
}

std::vector<Detection> most_confident(std::vector<Detection> dets, std::size_t max_count) {
  std::stable_sort(dets.begin(), dets.end(),
                   [](const Detection& a, const Detection& b) { return a.confidence > b.confidence; });
  if (dets.size() > max_count) dets.resize(max_count);
  return dets;
}

std::vector<Detection> non_max_suppression(std::vector<Detection> dets, const NmsParams& p) {
  // Stable sort keeps the decoder's order among equal confidences, so results do not depend on the sort.
  std::stable_sort(dets.begin(), dets.end(),
                   [](const Detection& a, const Detection& b) { return a.confidence > b.confidence; });
  std::vector<Detection> kept;
  for (const Detection& d : dets) {
    if (kept.size() >= p.max_detections) break;
    if (!is_valid(d.box)) continue;
    const bool suppressed = std::any_of(kept.begin(), kept.end(), [&](const Detection& k) {
      return (!p.per_class || k.class_id == d.class_id) && iou(k.box, d.box) > p.iou_threshold;
    });
    if (!suppressed) kept.push_back(d);
  }
  return kept;
}

}  // namespace ildvs::vision
