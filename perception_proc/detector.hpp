// Detectors behind one interface: an image in, labelled boxes with confidences out (source pixels, after
// NMS). Backends: `yolo` and `centernet` through OpenCV DNN, `color` (HSV threshold + contours). The decoding
// of every backend's raw output is pure code in shared/vision; these adapters only run OpenCV.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "perception_config.hpp"
#include "vision/detection.hpp"

namespace ildvs::perception {

struct DetectorTiming {
  std::int64_t inference_ns = 0;  // pre-processing and the network (or the colour threshold)
  std::int64_t post_ns = 0;       // decoding and NMS
};

class Detector {
 public:
  virtual ~Detector() = default;
  // Throws std::runtime_error when the image cannot be processed (empty, wrong type); the loop reports it as
  // an invalid sample and goes on.
  virtual std::vector<vision::Detection> detect(const cv::Mat& bgr, DetectorTiming& timing) = 0;
  virtual const std::vector<std::string>& class_names() const = 0;
  virtual std::string describe() const = 0;
};

// Loads the model and runs one warm-up inference on a blank image, so a missing or incompatible model file
// (wrong output layout, class count) fails at start-up with a message naming the file, never on the first
// camera frame. Throws std::runtime_error.
std::unique_ptr<Detector> make_detector(const DetectorConfig& config);

}  // namespace ildvs::perception
