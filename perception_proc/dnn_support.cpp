#include "dnn_support.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace ildvs::perception::dnn {

std::int64_t ns_since(Clock::time_point t) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - t).count();
}

vision::TensorView view_of(const cv::Mat& m) {
  if (m.type() != CV_32F || !m.isContinuous())
    throw std::runtime_error("network output is not a dense float tensor");
  vision::TensorView t;
  t.data = {m.ptr<float>(), m.total()};
  t.dims = std::min(m.dims, 4);
  for (int i = 0; i < t.dims; ++i)
    t.shape[static_cast<std::size_t>(i)] = m.size[i];
  return t;
}

void check_image(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw std::runtime_error("detector needs a non-empty 8-bit BGR image");
}

cv::Mat fit(const cv::Mat& bgr, const vision::ImageMapping& m, const cv::Scalar& pad) {
  cv::Mat resized;
  cv::resize(bgr, resized, {m.scaled_width(), m.scaled_height()}, 0, 0, cv::INTER_LINEAR);
  if (resized.cols == m.net_width && resized.rows == m.net_height) return resized;
  cv::Mat canvas(m.net_height, m.net_width, CV_8UC3, pad);
  resized.copyTo(
      canvas(cv::Rect(static_cast<int>(m.pad_x), static_cast<int>(m.pad_y), resized.cols, resized.rows)));
  return canvas;
}

cv::dnn::Net load(const std::string& what, const std::function<cv::dnn::Net()>& reader, int threads) {
  cv::dnn::Net net;
  try {
    net = reader();
  } catch (const cv::Exception& e) {
    throw std::runtime_error(what + ": cannot be loaded by OpenCV DNN: " + e.msg);
  }
  if (net.empty()) throw std::runtime_error(what + ": OpenCV DNN read no network from it");
  net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  cv::setNumThreads(threads);
  return net;
}

}  // namespace ildvs::perception::dnn
