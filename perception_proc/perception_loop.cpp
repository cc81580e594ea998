#include "perception_loop.hpp"

#include <chrono>
#include <thread>

#include "tracking_loop.hpp"

namespace ildvs::perception {

vision::TrackerParams tracker_params(const PerceptionConfig& c) {
  return {{c.target.class_id},
          static_cast<float>(c.target.min_confidence),
          c.target.max_misses,
          c.target.min_iou};
}

int initial_width(const PerceptionConfig& c) {
  return c.source.kind == SourceConfig::Kind::camera ? c.source.width : 640;
}
int initial_height(const PerceptionConfig& c) {
  return c.source.kind == SourceConfig::Kind::camera ? c.source.height : 480;
}

std::unique_ptr<FrameLoop> make_frame_loop(const PerceptionConfig& config, FrameSource& source,
                                           Detector& detector, FeatureSink& sink,
                                           AnnotationWriter* annotation) {
  check_class_names(detector.class_names());
  if (config.tracking.mode == TrackingConfig::Mode::flow)
    return std::make_unique<TrackingLoop>(config, source, detector, sink, annotation);
  return std::make_unique<PerceptionLoop>(config, source, detector, sink, annotation);
}

void publish_counted(FeatureSink& sink, const FrameReport& report, LoopCounters& counters,
                     std::string& error) {
  try {
    sink.publish(report);
    ++counters.published;
  } catch (const std::exception& e) {
    ++counters.publish_errors;
    error += (error.empty() ? "" : "; ") + std::string("publish: ") + e.what();
  }
  counters.valid += report.features.valid ? 1 : 0;
  counters.lost += report.state == vision::TrackState::lost ? 1 : 0;
}

FrameLoop::TimedRead FrameLoop::read_frame(FrameSource& source, Frame& frame) {
  last_error_.clear();
  TimedRead r;
  r.start_ns = clock::monotonic_ns();
  r.result = source.read(frame);
  r.end_ns = clock::monotonic_ns();
  if (r.result.status == ReadStatus::error) {
    ++counters_.read_errors;
    last_error_ = r.result.error;
  } else if (r.result.status == ReadStatus::frame) {
    ++counters_.frames;
  }
  return r;
}

PerceptionLoop::PerceptionLoop(const PerceptionConfig& c, FrameSource& source, Detector& detector,
                               FeatureSink& sink, AnnotationWriter* annotation)
    : config_(c),
      source_(source),
      detector_(detector),
      sink_(sink),
      annotation_(annotation),
      tracker_(tracker_params(c)),
      faults_(c.faults),
      features_({static_cast<std::size_t>(c.filter_window), initial_width(c), initial_height(c)}),
      width_(c.source.kind == SourceConfig::Kind::camera ? c.source.width : 0),
      height_(c.source.kind == SourceConfig::Kind::camera ? c.source.height : 0) {}

PerceptionLoop::Step PerceptionLoop::step() {
  const TimedRead timed = read_frame(source_, frame_);
  const ReadResult& read = timed.result;
  if (read.status == ReadStatus::end) return Step::end;
  const std::int64_t t0 = timed.start_ns, t1 = timed.end_ns;

  std::vector<vision::Detection> detections;
  DetectorTiming timing;
  if (read.status == ReadStatus::frame) {
    if (frame_.image.cols != width_ || frame_.image.rows != height_) {
      // A new image size (first frame, or a camera that delivers another mode): the NODE features normalise
      // by it, so the filter restarts with it.
      width_ = frame_.image.cols;
      height_ = frame_.image.rows;
      features_ = vision::FeaturePipeline({static_cast<std::size_t>(config_.filter_window), width_, height_});
      tracker_.reset();
    }
    ++counters_.detections;
    if (config_.tracking.detector_delay_s > 0)  // standing for a slower detector (benches, tests)
      std::this_thread::sleep_for(std::chrono::duration<double>(config_.tracking.detector_delay_s));
    try {
      detections = detector_.detect(frame_.image, timing);
    } catch (const std::exception& e) {
      ++counters_.detect_errors;
      last_error_ = frame_.origin + ": detector: " + e.what();
      detections.clear();
    }
  }
  if (config_.faults.any() && read.status == ReadStatus::frame)
    faults_.apply(detections, config_.target.class_id, width_, height_);
  const std::int64_t t2 = clock::monotonic_ns();

  // A frame without a measurement (read or detector error) counts as a miss, like a frame without the target.
  const vision::TrackUpdate track = tracker_.update(detections);
  const vision::Features f = features_.update(track, frame_.capture_mono_ns);
  FrameInfo info{
      ++seq_, frame_.stamp_ns, frame_.capture_mono_ns, static_cast<std::uint32_t>(config_.camera_id),
      width_, height_};
  last_ = make_report(info, f, detector_.class_names());
  last_.error = last_error_;
  const std::int64_t t3 = clock::monotonic_ns();

  publish_counted(sink_, last_, counters_, last_error_);
  const std::int64_t t4 = clock::monotonic_ns();

  if (read.status == ReadStatus::frame) {
    latency_.add(vision::Stage::capture, t1 - t0);
    latency_.add(vision::Stage::inference, timing.inference_ns);
    latency_.add(vision::Stage::post, (t2 - t1 - timing.inference_ns) + (t3 - t2));
    latency_.add(vision::Stage::publish, t4 - t3);
    latency_.add(vision::Stage::total, t4 - t0);
  }

  // Annotation is a debugging aid: outside the timed stages, and its failure never stops publishing.
  if (annotation_ && read.status == ReadStatus::frame && seq_ % config_.output.annotate_every == 0) {
    try {
      cv::Mat shown = frame_.image.clone();
      draw_annotation(shown, detections, detector_.class_names(), last_, config_.output.desired_corners);
      annotation_->write(shown, seq_);
    } catch (const std::exception& e) {
      last_error_ += (last_error_.empty() ? "" : "; ") + std::string("annotation: ") + e.what();
    }
  }
  return Step::published;
}

}  // namespace ildvs::perception
