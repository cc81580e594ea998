// What the OpenCV DNN backends (dnn_detectors.cpp, nanodet_detector.cpp) share: loading a net with clear
// errors, a network output as a decoder's TensorView, the image check, placing the image in the net input,
// timing.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <opencv2/dnn.hpp>
#include <string>

#include "vision/image_mapping.hpp"
#include "vision/tensor_view.hpp"

namespace ildvs::perception::dnn {

using Clock = std::chrono::steady_clock;
std::int64_t ns_since(Clock::time_point t);

// Throws std::runtime_error when the output is not a dense float tensor.
vision::TensorView view_of(const cv::Mat& m);

// Throws std::runtime_error unless the image is a non-empty 8-bit BGR image.
void check_image(const cv::Mat& bgr);

// The image placed in the net input: resized by the mapping, the rest padded with `pad` (BGR).
cv::Mat fit(const cv::Mat& bgr, const vision::ImageMapping& m, const cv::Scalar& pad);

// Reads a net with `reader` on the OpenCV CPU backend with `threads` threads; errors name `what`.
cv::dnn::Net load(const std::string& what, const std::function<cv::dnn::Net()>& reader, int threads);

}  // namespace ildvs::perception::dnn
