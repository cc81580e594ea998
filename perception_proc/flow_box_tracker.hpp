// Carries a box from frame to frame between detections by sparse optical flow: corners found inside the box
// (cv::goodFeaturesToTrack) are followed with pyramidal Lucas-Kanade (cv::calcOpticalFlowPyrLK); the box
// moves by the median of their shifts and scales by the median ratio of their distances to their centroid.
// Corners whose shift strays from the median are discarded; when fewer than `min_points` remain the box is
// lost. Chosen over OpenCV's KCF/MIL/CSRT trackers for its cost: a few dozen points cost well under a
// millisecond per 640 x 480 frame (docs/perception.md has the figures).
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "vision/detection.hpp"

namespace ildvs::perception {

struct FlowParams {
  int max_points = 64;
  int min_points = 6;
};

class FlowBoxTracker {
 public:
  explicit FlowBoxTracker(FlowParams params) : params_(params) {}

  // Starts from `box` on the 8-bit grey image. Returns false (and holds nothing) when the box has fewer than
  // min_points corners to follow.
  bool anchor(const cv::Mat& gray, const Box& box);
  // Follows the box onto the next grey image. Returns the moved box, or nothing when the points were lost
  // (then the tracker holds nothing until the next anchor).
  std::optional<Box> advance(const cv::Mat& gray);
  void drop();
  bool active() const { return box_.has_value(); }
  const std::optional<Box>& box() const { return box_; }

 private:
  FlowParams params_;
  cv::Mat prev_;
  std::vector<cv::Point2f> points_;
  std::optional<Box> box_;
};

}  // namespace ildvs::perception
