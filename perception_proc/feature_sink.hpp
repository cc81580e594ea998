// What ildvs-perception publishes for every processed frame, and where it goes. The sample mirrors the DDS
// Features type field for field (the DDS sink copies it into the wire struct); other sinks (a JSON-lines log,
// tests' in-process collectors) take the same value.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vision/feature_pipeline.hpp"

namespace ildvs::perception {

struct FeatureSample {
  std::uint64_t seq = 0;             // 1, 2, ... per process
  std::int64_t stamp_ns = 0;         // CLOCK_REALTIME at capture
  std::int64_t capture_mono_ns = 0;  // CLOCK_MONOTONIC at capture
  std::uint32_t camera_id = 0;
  std::uint32_t image_width = 0;
  std::uint32_t image_height = 0;
  bool valid = false;  // false: no measurement of the target in this frame
  vision::TrackState state = vision::TrackState::searching;
  std::string class_label;  // empty when not valid
  std::int32_t class_id = -1;
  double confidence = 0.0;
  std::array<double, 4> raw_box{};          // u_min, v_min, u_max, v_max [px]; zero when not valid
  std::array<double, 8> squared_corners{};  // C1..C4 of the squared box [px]; zero when not valid
  std::array<double, 8>
      filtered_corners{};  // the moving average: the VS features s [px]; zero when not valid
  std::uint32_t frames_in_filter = 0;
  std::int64_t filtered_capture_mono_ns = 0;  // mean capture time of the filtered detections (0: none)
  // true: the box is not a detection of this frame but was carried onto it from an earlier detection by the
  // frame-to-frame tracker (tracking mode flow); its stamps are still this frame's capture times.
  bool tracked = false;
  std::string error;  // why the frame gave no measurement (source or detector error), if it did
};

struct FrameInfo {
  std::uint64_t seq = 0;
  std::int64_t stamp_ns = 0;
  std::int64_t capture_mono_ns = 0;
  std::uint32_t camera_id = 0;
  int image_width = 0;
  int image_height = 0;
};

// Fills a sample from the pipeline's output. Box and corner fields are zeroed unless the frame measured the
// target, so a consumer can never act on stale corners marked invalid.
FeatureSample make_sample(const FrameInfo& frame, const vision::Features& features,
                          const std::vector<std::string>& class_names);

class FeatureSink {
 public:
  virtual ~FeatureSink() = default;
  // Throws std::runtime_error when the sample cannot be handed on (the loop logs it and goes on).
  virtual void publish(const FeatureSample& sample) = 0;
  virtual std::string describe() const = 0;
};

// One JSON object per line; the file is created (truncated) at construction. Throws std::runtime_error when
// it cannot be opened.
std::unique_ptr<FeatureSink> make_json_lines_sink(const std::string& path);
// Publishes to several sinks in order.
std::unique_ptr<FeatureSink> make_fan_out_sink(std::vector<std::unique_ptr<FeatureSink>> sinks);

std::string to_json(const FeatureSample& sample);

}  // namespace ildvs::perception
