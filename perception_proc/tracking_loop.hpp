// The decoupled loop (tracking mode flow): every frame the source delivers is published, at the source's
// rate; the detector runs in its own thread (DetectionWorker) on the newest frame; between detections the
// frame-to-frame tracker (FlowBoxTracker) carries the target's box onto each frame.
//
// A detection arrives a few frames after the frame it was made on. It goes through the TargetTracker (target
// choice and the loss rules count detections, as in the synchronous loop at the detector's rate) and is
// compared with the tracked box of its own frame (vision/box_handoff.hpp): the tracker is re-anchored on it
// at that frame and replayed over the frames since, so the box published for the current frame is the
// detection carried forward, not a stale one. Each sample carries its own frame's capture times and says
// whether its box was tracked; the moving average thus holds one box per published frame, each stamped with
// its frame's capture time, so `filtered_capture_mono_ns` stays the mean capture time of what is averaged.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "detection_worker.hpp"
#include "flow_box_tracker.hpp"
#include "perception_loop.hpp"
#include "vision/box_handoff.hpp"

namespace ildvs::perception {

class TrackingLoop : public FrameLoop {
 public:
  TrackingLoop(const PerceptionConfig& config, FrameSource& source, Detector& detector, FeatureSink& sink,
               AnnotationWriter* annotation);

  Step step() override;

 private:
  struct PastFrame {
    std::uint64_t index = 0;
    cv::Mat gray;
    std::optional<Box> box;  // the tracked box published for it
  };
  // Feeds a finished detection to the target tracker and re-anchors the box tracker; returns the target
  // tracker's update.
  vision::TrackUpdate on_detection(DetectionResult result);
  // Anchors the box tracker on `box` at frame `index` and follows it up to the newest frame.
  void anchor_and_replay(std::uint64_t index, const Box& box);
  void restart(int width, int height);
  void record_drift(double px);

  const PerceptionConfig& config_;
  FrameSource& source_;
  const std::vector<std::string>& class_names_;
  FeatureSink& sink_;
  AnnotationWriter* annotation_;
  vision::TargetTracker tracker_;
  vision::FeaturePipeline features_;
  vision::HandoffParams handoff_;
  FlowBoxTracker flow_;
  Frame frame_;
  cv::Mat gray_;
  std::deque<PastFrame> history_;            // the frames since the oldest detection that may still arrive
  std::optional<vision::Detection> target_;  // the last detection of the target (class, confidence)
  bool has_target_ = false;  // the target tracker holds a target (acquired, tracking or missed)
  int misses_ = 0;
  std::uint32_t track_id_ = 0;
  int coast_ = 0;  // frames the current box was carried since its detection's frame
  std::vector<double> drifts_;
  std::uint64_t seq_ = 0;
  int width_ = 0, height_ = 0;
  DetectionWorker worker_;  // last: its thread stops before the members it uses go
};

}  // namespace ildvs::perception
