// Greedy non-maximum suppression: keep the most confident box, drop those overlapping it by more than the IoU
// threshold, repeat.
#pragma once

#include <cstddef>
#include <vector>

#include "vision/detection.hpp"

namespace ildvs::vision {

struct NmsParams {
  double iou_threshold = 0.45;  // drop a box whose IoU with a kept one exceeds this
  bool per_class = true;        // only boxes of the same class suppress each other
  std::size_t max_detections = 100;
};

// The `max_count` most confident detections, most confident first (stable among equal confidences): a
// decoder's top-k before NMS.
std::vector<Detection> most_confident(std::vector<Detection> detections, std::size_t max_count);

// The kept detections, most confident first.
std::vector<Detection> non_max_suppression(std::vector<Detection> detections, const NmsParams& params);

}  // namespace ildvs::vision
