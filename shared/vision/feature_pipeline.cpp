#include "vision/feature_pipeline.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ildvs::vision {

// The core's filters refuse a bad window with a Status; here, at configuration time, it is an error.
FeaturePipeline::FeaturePipeline(FeatureParams p) : params_(p) {
  if (filter_.set_window(p.filter_window) != Status::ok ||
      capture_times_.set_window(p.filter_window) != Status::ok) {
    throw std::invalid_argument("moving-average window " + std::to_string(p.filter_window) + " outside 1.." +
                                std::to_string(CornerFilter::capacity));
  }
  if (p.image_width <= 0 || p.image_height <= 0) {
    throw std::invalid_argument("feature pipeline: image size must be positive");
  }
}

void FeaturePipeline::reset() {
  filter_.reset();
  capture_times_.reset();
  last_ = Features{};
}

Features FeaturePipeline::update(const TrackUpdate& track, std::int64_t capture_ns) {
  if (track.state == TrackState::acquired || track.state == TrackState::lost ||
      track.state == TrackState::searching) {
    filter_.reset();
    capture_times_.reset();
  }
  Features f;
  f.state = track.state;
  f.track_id = track.track_id;
  if (track.target && (track.state == TrackState::acquired || track.state == TrackState::tracking)) {
    f.valid = true;
    f.detection = *track.target;
    f.squared = square(track.target->box);
    filter_.push(corner_features(f.squared));
    if (capture_times_.empty()) time_base_ns_ = capture_ns;
    capture_times_.push(Eigen::Matrix<double, 1, 1>(static_cast<double>(capture_ns - time_base_ns_)));
    f.corners = filter_.mean();
    f.node = node_features(box_from_corners(f.corners), params_.image_width, params_.image_height);
  } else if (track.state == TrackState::missed) {
    // No new measurement: report the filter's current state, marked invalid.
    f.corners = last_.corners;
    f.node = last_.node;
    f.squared = last_.squared;
  }
  f.frames_in_filter = filter_.size();
  if (!capture_times_.empty())
    f.filtered_capture_ns = time_base_ns_ + static_cast<std::int64_t>(std::llround(capture_times_.mean()(0)));
  last_ = f;
  return f;
}

}  // namespace ildvs::vision
