// The OpenCV DNN backends: YOLO (Darknet cfg + weights, ONNX YOLOv5/YOLOv8) and the converted CenterNet.
#include <opencv2/dnn.hpp>
#include <stdexcept>

#include "detector.hpp"
#include "detectors.hpp"
#include "dnn_support.hpp"
#include "vision/centernet_decode.hpp"
#include "vision/image_mapping.hpp"
#include "vision/nms.hpp"
#include "vision/yolo_decode.hpp"

namespace ildvs::perception {
namespace {

using dnn::check_image;
using dnn::Clock;
using dnn::load;
using dnn::view_of;
std::int64_t since(Clock::time_point t) {
  return dnn::ns_since(t);
}

// YOLO's customary letterbox grey.
cv::Mat fit(const cv::Mat& bgr, const vision::ImageMapping& m) {
  return dnn::fit(bgr, m, cv::Scalar::all(114));
}

class YoloDetector final : public Detector {
 public:
  explicit YoloDetector(const DetectorConfig& c) : c_(c) {
    const bool darknet = c.layout == vision::YoloLayout::darknet;
    what_ = darknet ? c.darknet_cfg + " + " + c.model : c.model;
    net_ = load(
        what_,
        [&] {
          return darknet ? cv::dnn::readNetFromDarknet(c.darknet_cfg, c.model)
                         : cv::dnn::readNetFromONNX(c.model);
        },
        c.threads);
    outputs_ = net_.getUnconnectedOutLayersNames();
    params_ = {c.layout, static_cast<int>(c.class_names.size()), static_cast<float>(c.confidence)};
    // Warm-up on a blank frame: checks that every output has the configured layout and class count.
    DetectorTiming t;
    try {
      detect(cv::Mat(c.input_height, c.input_width, CV_8UC3, cv::Scalar::all(0)), t);
    } catch (const std::exception& e) {
      throw std::runtime_error(what_ + ": " + e.what());
    }
  }

  std::vector<vision::Detection> detect(const cv::Mat& bgr, DetectorTiming& timing) override {
    check_image(bgr);
    const auto t0 = Clock::now();
    const auto mapping = c_.letterbox ? vision::letterbox(bgr.cols, bgr.rows, c_.input_width, c_.input_height)
                                      : vision::stretch(bgr.cols, bgr.rows, c_.input_width, c_.input_height);
    net_.setInput(cv::dnn::blobFromImage(fit(bgr, mapping), 1.0 / 255.0, {}, {}, /*swapRB=*/true, false));
    std::vector<cv::Mat> outs;
    try {
      net_.forward(outs, outputs_);
    } catch (const cv::Exception& e) {
      throw std::runtime_error("inference failed: " + e.msg);
    }
    timing.inference_ns = since(t0);
    const auto t1 = Clock::now();
    std::vector<vision::Detection> candidates;
    for (const cv::Mat& out : outs) {
      const auto view = view_of(out);
      vision::check_yolo_shape(view, params_);
      const auto d = vision::decode_yolo(view, params_, mapping);
      candidates.insert(candidates.end(), d.begin(), d.end());
    }
    auto kept = vision::non_max_suppression(std::move(candidates), {c_.nms_iou, true, 100});
    timing.post_ns = since(t1);
    return kept;
  }

  const std::vector<std::string>& class_names() const override { return c_.class_names; }
  std::string describe() const override {
    return "yolo (" + std::string(vision::to_string(c_.layout)) + ", " + std::to_string(c_.input_width) +
           "x" + std::to_string(c_.input_height) + (c_.letterbox ? " letterbox" : " stretch") + ") " + what_;
  }

 private:
  DetectorConfig c_;
  std::string what_;
  cv::dnn::Net net_;
  std::vector<std::string> outputs_;
  vision::YoloDecodeParams params_;
};

class CenterNetDetector final : public Detector {
 public:
  // Output names given by tools/fetch-models (the model's own head names).
  static constexpr const char* heatmap_output = "tower_0/keypoints";
  static constexpr const char* distances_output = "tower_0/wh";

  explicit CenterNetDetector(const DetectorConfig& c) : c_(c) {
    net_ = load(
        c.model, [&] { return cv::dnn::readNetFromTensorflow(c.model); }, c.threads);
    for (const char* name : {heatmap_output, distances_output}) {
      if (net_.getLayerId(name) < 0) {
        throw std::runtime_error(c.model + ": no layer '" + name +
                                 "': not a graph made by tools/fetch-models");
      }
    }
    params_ = {static_cast<int>(c.class_names.size()), 4, static_cast<float>(c.confidence), 100};
    DetectorTiming t;
    try {
      detect(cv::Mat(512, 512, CV_8UC3, cv::Scalar::all(0)), t);
    } catch (const std::exception& e) {
      throw std::runtime_error(c.model + ": " + e.what());
    }
  }

  std::vector<vision::Detection> detect(const cv::Mat& bgr, DetectorTiming& timing) override {
    check_image(bgr);
    const auto t0 = Clock::now();
    const auto mapping = vision::stretch(bgr.cols, bgr.rows, c_.input_width, c_.input_height);
    // The model takes RGB in 0..255, stretched to 512 x 512 (as @vladmandic/human feeds it).
    net_.setInput(
        cv::dnn::blobFromImage(bgr, 1.0, {c_.input_width, c_.input_height}, {}, /*swapRB=*/true, false));
    std::vector<cv::Mat> outs;
    try {
      net_.forward(outs, std::vector<cv::String>{heatmap_output, distances_output});
    } catch (const cv::Exception& e) {
      throw std::runtime_error("inference failed: " + e.msg);
    }
    timing.inference_ns = since(t0);
    const auto t1 = Clock::now();
    auto candidates = vision::decode_centernet(view_of(outs[0]), view_of(outs[1]), params_, mapping);
    auto kept = vision::non_max_suppression(std::move(candidates), {c_.nms_iou, true, 100});
    timing.post_ns = since(t1);
    return kept;
  }

  const std::vector<std::string>& class_names() const override { return c_.class_names; }
  std::string describe() const override { return "centernet (MobileNetV3, 512x512) " + c_.model; }

 private:
  DetectorConfig c_;
  cv::dnn::Net net_;
  vision::CenterNetParams params_;
};

}  // namespace

std::unique_ptr<Detector> make_yolo_detector(const DetectorConfig& c) {
  return std::make_unique<YoloDetector>(c);
}
std::unique_ptr<Detector> make_centernet_detector(const DetectorConfig& c) {
  return std::make_unique<CenterNetDetector>(c);
}

}  // namespace ildvs::perception
