// Annotated frames as in the paper's figures: every detection, the target's raw and squared box, the filtered
// corners C1..C4 and, when configured, the desired corners G1..G4 with the error vectors between them.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "feature_sink.hpp"
#include "perception_config.hpp"
#include "vision/detection.hpp"

namespace ildvs::perception {

// Draws onto `image` (BGR).
void draw_annotation(cv::Mat& image, const std::vector<vision::Detection>& detections,
                     const std::vector<std::string>& class_names, const FrameReport& report,
                     const std::optional<std::array<double, 8>>& desired_corners);

class AnnotationWriter {
 public:
  virtual ~AnnotationWriter() = default;
  // Throws std::runtime_error when the image cannot be written.
  virtual void write(const cv::Mat& annotated, std::uint64_t seq) = 0;
};

// images: <dir>/frame_<seq>.jpg (directory created); video: MJPG .avi at `fps`. Throws std::runtime_error.
std::unique_ptr<AnnotationWriter> make_annotation_writer(const OutputConfig& output, double fps);

}  // namespace ildvs::perception
