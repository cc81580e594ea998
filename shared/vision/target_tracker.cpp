#include "vision/target_tracker.hpp"

#include <algorithm>
#include <stdexcept>

#include "names/enum_names.hpp"

namespace ildvs::vision {

constexpr names::EnumName<TrackState> track_state_names[] = {{TrackState::searching, "searching"},
                                                             {TrackState::acquired, "acquired"},
                                                             {TrackState::tracking, "tracking"},
                                                             {TrackState::missed, "missed"},
                                                             {TrackState::lost, "lost"}};
static_assert(names::enum_names_complete(track_state_names, TrackState::lost));

std::string_view to_string(TrackState s) {
  return names::enum_name(track_state_names, s);
}

TargetTracker::TargetTracker(TrackerParams p) : params_(std::move(p)) {
  if (params_.max_misses < 1) throw std::invalid_argument("tracker: max_misses must be >= 1");
  if (!(params_.min_confidence >= 0.0f && params_.min_confidence <= 1.0f) ||
      !(params_.min_iou >= 0.0 && params_.min_iou <= 1.0)) {
    throw std::invalid_argument("tracker: min_confidence and min_iou must lie in [0, 1]");
  }
}

bool TargetTracker::accepted(const Detection& d) const {
  if (!(d.confidence >= params_.min_confidence) || !is_valid(d.box)) return false;
  return params_.class_ids.empty() ||
         std::find(params_.class_ids.begin(), params_.class_ids.end(), d.class_id) != params_.class_ids.end();
}

void TargetTracker::reset() {
  last_box_.reset();
  misses_ = 0;
}

TrackUpdate TargetTracker::update(std::span<const Detection> detections) {
  const Detection* best = nullptr;
  if (!last_box_) {
    for (const Detection& d : detections) {
      if (accepted(d) && (!best || d.confidence > best->confidence)) best = &d;
    }
    if (!best) return {TrackState::searching, std::nullopt, 0, track_id_};
    last_box_ = best->box;
    misses_ = 0;
    return {TrackState::acquired, *best, 0, ++track_id_};
  }

  // Association by overlap, not confidence: the target is whichever acceptable box overlaps its last box
  // most.
  double best_iou = 0.0;
  for (const Detection& d : detections) {
    if (!accepted(d)) continue;
    const double o = iou(*last_box_, d.box);
    if (o >= params_.min_iou &&
        (!best || o > best_iou || (o == best_iou && d.confidence > best->confidence))) {
      best = &d;
      best_iou = o;
    }
  }
  if (best) {
    last_box_ = best->box;
    misses_ = 0;
    return {TrackState::tracking, *best, 0, track_id_};
  }
  ++misses_;
  if (misses_ >= params_.max_misses) {
    const int misses = misses_;
    reset();
    return {TrackState::lost, std::nullopt, misses, track_id_};
  }
  return {TrackState::missed, std::nullopt, misses_, track_id_};
}

}  // namespace ildvs::vision
