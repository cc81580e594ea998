// A detector's output: a labelled box with a confidence, in source-image pixels.
#pragma once

#include "core/box_features.hpp"

namespace ildvs::vision {

struct Detection {
  Box box;               // pixels of the source image
  int class_id = -1;     // index into the detector's class names
  float confidence = 0;  // [0, 1]
};

// Intersection over union of two boxes; 0 when either is degenerate.
double iou(const Box& a, const Box& b);

}  // namespace ildvs::vision
