#include "tracking_loop.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace ildvs::perception {
namespace {

// Frames kept for replaying the tracker from a detection's frame: more than a detection at 3 fps takes at 30.
constexpr std::size_t kHistoryFrames = 48;
constexpr std::size_t kDriftSamples = 4096;

}  // namespace

TrackingLoop::TrackingLoop(const PerceptionConfig& c, FrameSource& source, Detector& detector,
                           FeatureSink& sink, AnnotationWriter* annotation)
    : config_(c),
      source_(source),
      class_names_(detector.class_names()),
      sink_(sink),
      annotation_(annotation),
      tracker_(tracker_params(c)),
      features_({static_cast<std::size_t>(c.filter_window), initial_width(c), initial_height(c)}),
      handoff_{c.tracking.min_iou, c.tracking.max_coast_frames},
      flow_({c.tracking.max_points, c.tracking.min_points}),
      width_(c.source.kind == SourceConfig::Kind::camera ? c.source.width : 0),
      height_(c.source.kind == SourceConfig::Kind::camera ? c.source.height : 0),
      worker_(detector, c.faults, c.target.class_id, c.tracking.detector_delay_s) {}

void TrackingLoop::restart(int width, int height) {
  width_ = width;
  height_ = height;
  features_ = vision::FeaturePipeline({static_cast<std::size_t>(config_.filter_window), width_, height_});
  tracker_.reset();
  flow_.drop();
  history_.clear();
  has_target_ = false;
  target_.reset();
}

void TrackingLoop::record_drift(double px) {
  if (drifts_.size() == kDriftSamples) drifts_.erase(drifts_.begin());
  drifts_.push_back(px);
  ++counters_.drift_samples;
  std::vector<double> sorted = drifts_;
  const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  counters_.drift_median_px = *mid;
}

void TrackingLoop::anchor_and_replay(std::uint64_t index, const Box& box) {
  const auto at =
      std::find_if(history_.begin(), history_.end(), [&](const PastFrame& p) { return p.index == index; });
  if (at == history_.end() || !flow_.anchor(at->gray, box)) {
    // The detection's frame is no longer held (or the box has nothing to follow): nothing can be carried.
    flow_.drop();
    for (auto p = at; p != history_.end(); ++p)
      p->box.reset();
    return;
  }
  at->box = box;
  coast_ = 0;
  for (auto p = std::next(at); p != history_.end(); ++p) {
    // Once the points are lost the later frames had no box: a later detection of one of them must not be
    // judged against the box the tracker published before this re-anchoring.
    p->box = flow_.active() ? flow_.advance(p->gray) : std::nullopt;
    if (p->box) ++coast_;
  }
}

vision::TrackUpdate TrackingLoop::on_detection(DetectionResult r) {
  ++counters_.detections;
  if (!r.error.empty()) {
    ++counters_.detect_errors;
    last_error_ = "detector: " + r.error;
  }
  const vision::TrackUpdate u = tracker_.update(r.detections);
  has_target_ = u.state == vision::TrackState::acquired || u.state == vision::TrackState::tracking ||
                u.state == vision::TrackState::missed;
  misses_ = u.misses;
  track_id_ = u.track_id;
  if (!u.target) {
    // Missed, lost or nothing in view: a box the detector does not confirm is not carried on.
    flow_.drop();
    if (!has_target_) target_.reset();
    return u;
  }
  target_ = u.target;
  const auto at = std::find_if(history_.begin(), history_.end(),
                               [&](const PastFrame& p) { return p.index == r.frame_index; });
  const std::optional<Box> tracked = at == history_.end() ? std::nullopt : at->box;
  if (u.state == vision::TrackState::tracking) {
    switch (vision::judge(tracked, u.target->box, handoff_)) {
      case vision::HandoffVerdict::agree:
        record_drift(vision::centre_drift_px(*tracked, u.target->box));
        break;
      case vision::HandoffVerdict::disagree:
        // The boxes averaged since the last detection followed something else: start the average again.
        ++counters_.handoff_drops;
        features_.reset();
        break;
      case vision::HandoffVerdict::anchor:
        break;
    }
  }
  anchor_and_replay(r.frame_index, u.target->box);
  return u;
}

FrameLoop::Step TrackingLoop::step() {
  const TimedRead timed = read_frame(source_, frame_);
  const ReadResult& read = timed.result;
  if (read.status == ReadStatus::end) return Step::end;
  const std::int64_t t0 = timed.start_ns, t1 = timed.end_ns;

  std::optional<vision::TrackUpdate> detected;  // the target tracker's update, when a detection finished
  std::optional<Box> box;
  if (read.status == ReadStatus::error) {
    // No image: nothing to carry a box onto, and the target tracker counts a miss as in the synchronous loop.
    flow_.drop();
    history_.clear();
    const vision::TrackUpdate u = tracker_.update({});
    has_target_ = u.state == vision::TrackState::missed;
    misses_ = u.misses;
    detected = u;
  } else {
    if (frame_.image.cols != width_ || frame_.image.rows != height_)
      restart(frame_.image.cols, frame_.image.rows);
    cv::cvtColor(frame_.image, gray_, cv::COLOR_BGR2GRAY);
    if (flow_.active()) {
      box = flow_.advance(gray_);
      ++coast_;
      if (box && !vision::may_coast(coast_, handoff_)) {
        flow_.drop();
        box.reset();
      }
    }
    history_.push_back({frame_.index, gray_.clone(), box});
    if (history_.size() > kHistoryFrames) history_.pop_front();
    if (auto r = worker_.take()) {
      const std::int64_t inference_ns = r->timing.inference_ns;
      detected = on_detection(std::move(*r));
      latency_.add(vision::Stage::inference, inference_ns);
      box = flow_.active() ? flow_.box() : std::nullopt;
      history_.back().box = box;
    }
    // After taking the last result, so a detector faster than the camera gets every frame.
    worker_.offer(frame_.image, frame_.index);
  }

  // This frame's update of the feature pipeline: the carried box while there is one, else a miss while the
  // target tracker holds a target, else what the target tracker said (searching, or lost once).
  vision::TrackUpdate u;
  u.track_id = track_id_;
  if (box && target_) {
    u.state = detected && detected->state == vision::TrackState::acquired ? vision::TrackState::acquired
                                                                          : vision::TrackState::tracking;
    u.target = vision::Detection{*box, target_->class_id, target_->confidence};
  } else if (has_target_) {
    u.state = vision::TrackState::missed;
    u.misses = std::max(1, misses_);
  } else {
    u.state = detected && detected->state == vision::TrackState::lost ? vision::TrackState::lost
                                                                      : vision::TrackState::searching;
    u.misses = detected ? detected->misses : 0;
  }
  const vision::Features f = features_.update(u, frame_.capture_mono_ns);
  FrameInfo info{
      ++seq_, frame_.stamp_ns, frame_.capture_mono_ns, static_cast<std::uint32_t>(config_.camera_id),
      width_, height_};
  last_ = make_report(info, f, class_names_);
  // Detections arrive after their frame was published, so every box published here was carried by the
  // tracker (re-anchored on a detection or followed from one).
  last_.features.tracked = last_.features.valid;
  last_.error = last_error_;
  counters_.tracked += last_.features.tracked ? 1 : 0;
  const std::int64_t t2 = clock::monotonic_ns();
  publish_counted(sink_, last_, counters_, last_error_);
  const std::int64_t t3 = clock::monotonic_ns();

  if (read.status == ReadStatus::frame) {
    latency_.add(vision::Stage::capture, t1 - t0);
    latency_.add(vision::Stage::post, t2 - t1);
    latency_.add(vision::Stage::publish, t3 - t2);
    // From the frame's capture to its sample's publication: what the controller's age checks see.
    latency_.add(vision::Stage::total, t3 - frame_.capture_mono_ns);
  }
  if (annotation_ && read.status == ReadStatus::frame && seq_ % config_.output.annotate_every == 0) {
    try {
      cv::Mat shown = frame_.image.clone();
      std::vector<vision::Detection> shown_boxes;
      if (last_.features.valid) shown_boxes.push_back(u.target.value());
      draw_annotation(shown, shown_boxes, class_names_, last_, config_.output.desired_corners);
      annotation_->write(shown, seq_);
    } catch (const std::exception& e) {
      last_error_ += (last_error_.empty() ? "" : "; ") + std::string("annotation: ") + e.what();
    }
  }
  return Step::published;
}

}  // namespace ildvs::perception
