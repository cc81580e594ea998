// Runs the detector in its own thread so capture and publishing keep the camera's rate. One frame at a time:
// the loop offers every frame, and the worker takes one only when it is idle, so it always works on the
// newest frame and never on a queue of stale ones. The detector (and the fault injector) are used from the
// worker thread only.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "detector.hpp"
#include "vision/detector_faults.hpp"

namespace ildvs::perception {

struct DetectionResult {
  std::uint64_t frame_index = 0;  // the source's Frame::index of the detected frame
  std::vector<vision::Detection> detections;
  DetectorTiming timing;
  std::string error;  // the detector's exception, if it threw (detections then empty)
};

class DetectionWorker {
 public:
  // faults: applied to every detection (class and image size as in the synchronous loop). delay_s: added
  // before each detection, standing for a slower detector.
  DetectionWorker(Detector& detector, const vision::DetectorFaults& faults, int target_class, double delay_s);
  ~DetectionWorker();
  DetectionWorker(const DetectionWorker&) = delete;
  DetectionWorker& operator=(const DetectionWorker&) = delete;

  // Hands the frame over (copied) when the worker is idle and its last result was taken; returns whether it
  // did.
  bool offer(const cv::Mat& bgr, std::uint64_t frame_index);
  // The finished detection, once.
  std::optional<DetectionResult> take();
  // Blocks until the offered frame's result is ready (for a source that has ended).
  std::optional<DetectionResult> wait();

 private:
  void run();

  Detector& detector_;
  vision::DetectorFaultInjector faults_;
  int target_class_;
  double delay_s_;
  std::mutex mutex_;
  std::condition_variable changed_;
  cv::Mat pending_;
  std::uint64_t pending_index_ = 0;
  bool busy_ = false;  // a frame is offered or being detected
  std::optional<DetectionResult> result_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace ildvs::perception
