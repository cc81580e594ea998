#include "detection_worker.hpp"

#include <chrono>

namespace ildvs::perception {

DetectionWorker::DetectionWorker(Detector& detector, const vision::DetectorFaults& faults, int target_class,
                                 double delay_s)
    : detector_(detector), faults_(faults), target_class_(target_class), delay_s_(delay_s) {
  thread_ = std::thread([this] { run(); });
}

DetectionWorker::~DetectionWorker() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

bool DetectionWorker::offer(const cv::Mat& bgr, std::uint64_t frame_index) {
  std::lock_guard lock(mutex_);
  if (busy_ || result_) return false;
  // A copy: sources may decode the next frame into the same buffer.
  pending_ = bgr.clone();
  pending_index_ = frame_index;
  busy_ = true;
  changed_.notify_all();
  return true;
}

std::optional<DetectionResult> DetectionWorker::take() {
  std::lock_guard lock(mutex_);
  std::optional<DetectionResult> r = std::move(result_);
  result_.reset();
  return r;
}

std::optional<DetectionResult> DetectionWorker::wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !busy_ || result_.has_value(); });
  std::optional<DetectionResult> r = std::move(result_);
  result_.reset();
  return r;
}

void DetectionWorker::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stopping_ || (busy_ && !pending_.empty()); });
    if (stopping_) return;
    cv::Mat image = std::move(pending_);
    pending_.release();
    DetectionResult r;
    r.frame_index = pending_index_;
    lock.unlock();
    if (delay_s_ > 0) std::this_thread::sleep_for(std::chrono::duration<double>(delay_s_));
    try {
      r.detections = detector_.detect(image, r.timing);
    } catch (const std::exception& e) {
      r.error = e.what();
      r.detections.clear();
    }
    if (faults_.faults().any() && r.error.empty())
      faults_.apply(r.detections, target_class_, image.cols, image.rows);
    lock.lock();
    result_ = std::move(r);
    busy_ = false;
    changed_.notify_all();
  }
}

}  // namespace ildvs::perception
