// The paper's feature processing (docs/design.md §3.1) over the tracker's output: square the target box,
// average the squared corners over the last N detections, and derive the VS corners C1..C4 and the NODE
// features. The filter restarts when the target is lost or a new one is acquired, so corners of two objects
// are never averaged.
#pragma once

#include <cstddef>

#include "core/moving_average.hpp"
#include "vision/target_tracker.hpp"

namespace ildvs::vision {

struct FeatureParams {
  std::size_t filter_window = 50;  // N frames (the paper's 50); 1..CornerFilter::capacity
  int image_width = 640;           // for the NODE features' normalisation
  int image_height = 480;
};

struct Features {
  TrackState state = TrackState::searching;
  bool valid = false;   // true when this frame measured the target (acquired or tracking)
  Detection detection;  // the raw detector box of the target (zero when not valid)
  Box squared;          // its squared box
  CornerFeatures corners =
      CornerFeatures::Zero();                // filtered squared corners C1..C4 (the last ones when missed)
  NodeFeatures node = NodeFeatures::Zero();  // NODE features of the filtered box
  std::size_t frames_in_filter = 0;
  // The mean capture time of the detections in the filter (the clock the caller passes): the moment the
  // filtered corners describe, since a moving average of a steadily moving box is the box at the window's
  // mean time. The controller predicts the corners forward from it. 0 when the filter is empty.
  std::int64_t filtered_capture_ns = 0;
  std::uint32_t track_id = 0;
};

class FeaturePipeline {
 public:
  // Throws std::invalid_argument for a window outside 1..capacity or a non-positive image size.
  explicit FeaturePipeline(FeatureParams params);

  // capture_ns: when the frame of this update was captured.
  Features update(const TrackUpdate& track, std::int64_t capture_ns);
  void reset();

  const FeatureParams& params() const { return params_; }

 private:
  FeatureParams params_;
  CornerFilter filter_;
  // Capture times relative to the first one in the filter, so a double keeps nanoseconds exactly.
  MovingAverage<1, CornerFilter::capacity> capture_times_;
  std::int64_t time_base_ns_ = 0;
  Features last_;
};

}  // namespace ildvs::vision
