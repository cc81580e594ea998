// The classical backend: pixels inside an HSV range, cleaned by a morphological opening, grouped into
// external contours; each large enough contour is a box. Needs no weights (markers, simulation, bring-up).
#include <chrono>
#include <opencv2/imgproc.hpp>

#include "detectors.hpp"
#include "vision/nms.hpp"

namespace ildvs::perception {
namespace {

class ColorDetector final : public Detector {
 public:
  explicit ColorDetector(const DetectorConfig& c) : c_(c) {}

  std::vector<vision::Detection> detect(const cv::Mat& bgr, DetectorTiming& timing) override {
    if (bgr.empty() || bgr.type() != CV_8UC3)
      throw std::runtime_error("detector needs a non-empty 8-bit BGR image");
    const auto t0 = std::chrono::steady_clock::now();
    const ColorConfig& k = c_.color;
    cv::cvtColor(bgr, hsv_, cv::COLOR_BGR2HSV);
    if (k.hue_min <= k.hue_max) {
      cv::inRange(hsv_, cv::Scalar(k.hue_min, k.sat_min, k.val_min),
                  cv::Scalar(k.hue_max, k.sat_max, k.val_max), mask_);
    } else {  // the range wraps through hue 0 (reds)
      cv::Mat upper;
      cv::inRange(hsv_, cv::Scalar(k.hue_min, k.sat_min, k.val_min), cv::Scalar(179, k.sat_max, k.val_max),
                  mask_);
      cv::inRange(hsv_, cv::Scalar(0, k.sat_min, k.val_min), cv::Scalar(k.hue_max, k.sat_max, k.val_max),
                  upper);
      mask_ |= upper;
    }
    cv::morphologyEx(mask_, mask_, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(mask_, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    const auto t1 = std::chrono::steady_clock::now();
    std::vector<vision::Detection> out;
    for (const auto& contour : contours) {
      const double area = cv::contourArea(contour);
      if (area < k.min_area_px) continue;
      const cv::Rect r = cv::boundingRect(contour);
      // Confidence: how much of its box the blob fills (1 for a filled rectangle marker).
      const double fill = area / std::max(1.0, static_cast<double>(r.area()));
      out.push_back({{double(r.x), double(r.y), double(r.x + r.width), double(r.y + r.height)},
                     0,
                     static_cast<float>(std::min(1.0, fill))});
    }
    out = vision::non_max_suppression(std::move(out), {0.5, true, 100});
    std::erase_if(out, [&](const vision::Detection& d) { return d.confidence < c_.confidence; });
    const auto t2 = std::chrono::steady_clock::now();
    timing.inference_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
    timing.post_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t2 - t1).count();
    return out;
  }

  const std::vector<std::string>& class_names() const override { return c_.class_names; }
  std::string describe() const override {
    const ColorConfig& k = c_.color;
    return "color (HSV h " + std::to_string(k.hue_min) + ".." + std::to_string(k.hue_max) + ", s " +
           std::to_string(k.sat_min) + ".." + std::to_string(k.sat_max) + ", v " + std::to_string(k.val_min) +
           ".." + std::to_string(k.val_max) + ", class '" + k.class_name + "')";
  }

 private:
  DetectorConfig c_;
  cv::Mat hsv_, mask_;  // reused between frames
};

}  // namespace

std::unique_ptr<Detector> make_color_detector(const DetectorConfig& c) {
  return std::make_unique<ColorDetector>(c);
}

}  // namespace ildvs::perception
