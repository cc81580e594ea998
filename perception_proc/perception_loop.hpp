// One pass per frame: capture -> detect -> track -> features -> publish (-> annotate), timing each stage. A
// frame that cannot be read or processed still produces a sample (invalid, with the reason), so the consumer
// sees a live process and the tracker counts the miss towards an explicit `lost`.
#pragma once

#include <cstdint>
#include <string>

#include "annotator.hpp"
#include "detector.hpp"
#include "feature_sink.hpp"
#include "frame_source.hpp"
#include "perception_config.hpp"
#include "vision/feature_pipeline.hpp"
#include "vision/latency_stats.hpp"
#include "vision/target_tracker.hpp"

namespace ildvs::perception {

struct LoopCounters {
  std::uint64_t frames = 0;         // frames read successfully
  std::uint64_t read_errors = 0;    // frames the source failed on
  std::uint64_t detect_errors = 0;  // frames the detector failed on
  std::uint64_t publish_errors = 0;
  std::uint64_t valid = 0;  // samples with a measurement
  std::uint64_t lost = 0;   // explicit target-lost samples
  std::uint64_t published = 0;
};

class PerceptionLoop {
 public:
  // annotation may be null. The references must outlive the loop.
  PerceptionLoop(const PerceptionConfig& config, FrameSource& source, Detector& detector, FeatureSink& sink,
                 AnnotationWriter* annotation);

  enum class Step { published, end };
  // Processes one frame. Returns `end` when a finite source is exhausted.
  Step step();

  const LoopCounters& counters() const { return counters_; }
  const vision::LatencyStats& latency() const { return latency_; }
  const FeatureSample& last_sample() const { return last_; }
  // Errors of the last step (source, detector, sink, annotation), empty when none.
  const std::string& last_error() const { return last_error_; }

 private:
  const PerceptionConfig& config_;
  FrameSource& source_;
  Detector& detector_;
  FeatureSink& sink_;
  AnnotationWriter* annotation_;
  vision::TargetTracker tracker_;
  vision::DetectorFaultInjector faults_;
  vision::FeaturePipeline features_;
  vision::LatencyStats latency_;
  LoopCounters counters_;
  Frame frame_;
  FeatureSample last_;
  std::string last_error_;
  std::uint64_t seq_ = 0;
  int width_ = 0, height_ = 0;  // of the last good frame (the NODE normalisation follows the camera)
};

}  // namespace ildvs::perception
