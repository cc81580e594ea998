// The rules that hand a target box between the detector and a frame-to-frame box tracker (ildvs-perception's
// `tracking: {mode: flow}`): a tracked box is carried only while detections keep confirming it. Each
// detection is compared with the tracked box of the same frame: agreeing boxes re-anchor the tracker on the
// detection, a disagreeing one means the tracker drifted onto something else and its box is dropped. A box
// carried longer than `max_coast_frames` without a detection is dropped too. Pure: the tracker itself is
// OpenCV code in perception_proc.
#pragma once

#include <optional>

#include "vision/detection.hpp"

namespace ildvs::vision {

struct HandoffParams {
  double min_iou = 0.3;       // a tracked box overlapping its frame's detection less than this disagrees
  int max_coast_frames = 30;  // frames a box may be carried since the detection that anchored it
};

enum class HandoffVerdict {
  anchor,    // nothing was tracked at the detection's frame: start from the detection
  agree,     // the tracked box matched the detection: re-anchor on the detection
  disagree,  // the tracked box did not match: it is dropped, the detection replaces it
};

// tracked: the tracker's box at the detection's frame (none when it had no box then).
HandoffVerdict judge(const std::optional<Box>& tracked, const Box& detected, const HandoffParams& params);

// True while a box carried `frames_since_anchor` frames past its detection may still be published.
bool may_coast(int frames_since_anchor, const HandoffParams& params);

// How far a tracked box lies from the detection of the same frame: the distance of their centres [px].
double centre_drift_px(const Box& tracked, const Box& detected);

}  // namespace ildvs::vision
