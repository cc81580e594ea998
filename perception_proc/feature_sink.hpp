// What ildvs-perception publishes for every processed frame, and where it goes. The features sample is the
// core's value (core/feature_sample.hpp), the one the wire carries and the controller screens; the sinks get
// it with what only perception's own log and annotations show (the tracker's state, the frame's error).
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/feature_sample.hpp"
#include "vision/feature_pipeline.hpp"

namespace ildvs::perception {

struct FrameReport {
  FeatureSample features;
  vision::TrackState state = vision::TrackState::searching;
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

// Fills a report from the pipeline's output. Box and corner fields are zeroed unless the frame measured the
// target, so a consumer can never act on stale corners marked invalid. The class label is names[class_id]
// (empty for an id without a name; check_class_names has made sure every name fits).
FrameReport make_report(const FrameInfo& frame, const vision::Features& features,
                        const std::vector<std::string>& class_names);

// Throws std::runtime_error naming the first class name too long for a sample's label (ClassLabel::max_size,
// the wire's bound): checked once at start-up instead of failing every frame.
void check_class_names(const std::vector<std::string>& class_names);

class FeatureSink {
 public:
  virtual ~FeatureSink() = default;
  // Throws std::runtime_error when the sample cannot be handed on (the loop logs it and goes on).
  virtual void publish(const FrameReport& report) = 0;
  virtual std::string describe() const = 0;
};

// One JSON object per line (to_json); the file is created (truncated) at construction. Throws
// std::runtime_error when it cannot be opened.
// Appends to `path` (a restart keeps the previous run's lines); at `max_bytes` the file becomes `path`.1,
// replacing an older one, and a new file starts: a robot PC's disk never fills with it, and the latest lines
// are always in `path`.
std::unique_ptr<FeatureSink> make_json_lines_sink(const std::string& path, std::uint64_t max_bytes);
// Publishes to several sinks in order.
std::unique_ptr<FeatureSink> make_fan_out_sink(std::vector<std::unique_ptr<FeatureSink>> sinks);

// The sample's JSON (wire/features_wire.hpp: every wire field, lossless) with the tracker's "state" after
// "valid" and the frame's "error" last.
nlohmann::ordered_json to_json(const FrameReport& report);

}  // namespace ildvs::perception
