#include "vision/feature_pipeline.hpp"

#include <stdexcept>

namespace ildvs::vision {

FeaturePipeline::FeaturePipeline(FeatureParams p) : params_(p), filter_(p.filter_window) {
  if (p.image_width <= 0 || p.image_height <= 0) {
    throw std::invalid_argument("feature pipeline: image size must be positive");
  }
}

void FeaturePipeline::reset() {
  filter_.reset();
  last_ = Features{};
}

Features FeaturePipeline::update(const TrackUpdate& track) {
  if (track.state == TrackState::acquired || track.state == TrackState::lost ||
      track.state == TrackState::searching) {
    filter_.reset();
  }
  Features f;
  f.state = track.state;
  f.track_id = track.track_id;
  if (track.target && (track.state == TrackState::acquired || track.state == TrackState::tracking)) {
    f.valid = true;
    f.detection = *track.target;
    f.squared = square(track.target->box);
    filter_.push(corner_features(f.squared));
    f.corners = filter_.mean();
    f.node = node_features(box_from_corners(f.corners), params_.image_width, params_.image_height);
  } else if (track.state == TrackState::missed) {
    // No new measurement: report the filter's current state, marked invalid.
    f.corners = last_.corners;
    f.node = last_.node;
    f.squared = last_.squared;
  }
  f.frames_in_filter = filter_.size();
  last_ = f;
  return f;
}

}  // namespace ildvs::vision
