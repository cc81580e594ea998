// The frame loops of ildvs-perception behind one interface (main and the tests drive either), and the
// synchronous one (tracking mode sync): one pass per frame: capture -> detect -> track -> features -> publish
// (-> annotate), timing each stage. A frame that cannot be read or processed still produces a sample
// (invalid, with the reason), so the consumer sees a live process and the tracker counts the miss towards an
// explicit `lost`. The decoupled loop (tracking mode flow) is tracking_loop.hpp.
#pragma once

#include <cstdint>
#include <memory>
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
  std::uint64_t detections = 0;     // detector runs (every frame in sync mode)
  std::uint64_t tracked = 0;        // valid samples whose box the frame-to-frame tracker carried
  std::uint64_t handoff_drops = 0;  // tracked boxes dropped because a detection disagreed with them
  std::uint64_t drift_samples = 0;  // detections compared with the tracked box of their frame
  double drift_median_px = 0.0;     // median centre distance of those comparisons
};

class FrameLoop {
 public:
  virtual ~FrameLoop() = default;
  enum class Step { published, end };
  // Processes one frame. Returns `end` when a finite source is exhausted.
  virtual Step step() = 0;

  const LoopCounters& counters() const { return counters_; }
  const vision::LatencyStats& latency() const { return latency_; }
  const FrameReport& last_report() const { return last_; }
  // Errors of the last step (source, detector, sink, annotation), empty when none.
  const std::string& last_error() const { return last_error_; }

 protected:
  struct TimedRead {
    ReadResult result;
    std::int64_t start_ns = 0;  // monotonic, around the read: the capture stage
    std::int64_t end_ns = 0;
  };
  // A step's start: clears last_error_, reads the next frame into `frame` and times the read; counts the
  // frame, or the read error (whose reason becomes last_error_).
  TimedRead read_frame(FrameSource& source, Frame& frame);

  LoopCounters counters_;
  vision::LatencyStats latency_;
  FrameReport last_;
  std::string last_error_;
};

// The loop `config.tracking.mode` selects. annotation may be null. The references must outlive the loop.
// Throws std::runtime_error when a detector class name does not fit a sample (check_class_names).
std::unique_ptr<FrameLoop> make_frame_loop(const PerceptionConfig& config, FrameSource& source,
                                           Detector& detector, FeatureSink& sink,
                                           AnnotationWriter* annotation);

vision::TrackerParams tracker_params(const PerceptionConfig& config);
// The image size the filter normalises by before the first frame: the camera's requested mode, else VGA.
int initial_width(const PerceptionConfig& config);
int initial_height(const PerceptionConfig& config);

// Hands the report to the sink and counts it; a sink failure is appended to `error`.
void publish_counted(FeatureSink& sink, const FrameReport& report, LoopCounters& counters,
                     std::string& error);

class PerceptionLoop : public FrameLoop {
 public:
  // annotation may be null. The references must outlive the loop.
  PerceptionLoop(const PerceptionConfig& config, FrameSource& source, Detector& detector, FeatureSink& sink,
                 AnnotationWriter* annotation);

  Step step() override;

 private:
  const PerceptionConfig& config_;
  FrameSource& source_;
  Detector& detector_;
  FeatureSink& sink_;
  AnnotationWriter* annotation_;
  vision::TargetTracker tracker_;
  vision::DetectorFaultInjector faults_;
  vision::FeaturePipeline features_;
  Frame frame_;
  std::uint64_t seq_ = 0;
  int width_ = 0, height_ = 0;  // of the last good frame (the NODE normalisation follows the camera)
};

}  // namespace ildvs::perception
