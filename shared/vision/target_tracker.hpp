// Target selection kept across frames. The tracker locks onto the most confident detection of an accepted
// class and then follows it by overlap with its last box, so a second object of the same class (a second cup)
// never takes over while the first is still seen. After `max_misses` consecutive frames without it, it
// reports one explicit `lost` update and searches again.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "vision/detection.hpp"

namespace ildvs::vision {

enum class TrackState : std::uint8_t {
  searching,  // no target yet (or after a loss): nothing acceptable in view
  acquired,   // a new target was selected this frame
  tracking,   // the target was seen again this frame
  missed,     // the target was not seen this frame; fewer than max_misses in a row so far
  lost,       // max_misses frames in a row without the target: given up (sent once, then searching)
};
std::string_view to_string(TrackState state);

struct TrackerParams {
  std::vector<int> class_ids;   // accepted classes; empty accepts every class
  float min_confidence = 0.5f;  // detections below are ignored
  int max_misses = 5;           // K: consecutive misses that make the target lost (>= 1)
  double min_iou = 0.2;         // overlap with the last box needed to be the same object
};

struct TrackUpdate {
  TrackState state = TrackState::searching;
  std::optional<Detection> target;  // set when acquired or tracking
  int misses = 0;                   // consecutive frames without the target
  std::uint32_t track_id = 0;       // increments on every acquisition (0: never acquired)
};

class TargetTracker {
 public:
  // Throws std::invalid_argument for max_misses < 1 or thresholds outside [0, 1].
  explicit TargetTracker(TrackerParams params);

  TrackUpdate update(std::span<const Detection> detections);
  // Forget the target (operator reset, source restart); the next update searches.
  void reset();

  const TrackerParams& params() const { return params_; }

 private:
  bool accepted(const Detection& d) const;

  TrackerParams params_;
  std::optional<Box> last_box_;
  int misses_ = 0;
  std::uint32_t track_id_ = 0;
};

}  // namespace ildvs::vision
