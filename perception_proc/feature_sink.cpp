#include "feature_sink.hpp"

#include <cstdio>
#include <stdexcept>

#include "core/box_features.hpp"
#include "wire/features_wire.hpp"

namespace ildvs::perception {
namespace {

class JsonLinesSink final : public FeatureSink {
 public:
  JsonLinesSink(std::string path, std::uint64_t max_bytes) : path_(std::move(path)), max_bytes_(max_bytes) {
    open();
  }
  ~JsonLinesSink() override { std::fclose(file_); }
  JsonLinesSink(const JsonLinesSink&) = delete;
  JsonLinesSink& operator=(const JsonLinesSink&) = delete;

  void publish(const FrameReport& r) override {
    // Error texts and labels are bytes (file names, detector output): invalid UTF-8 shows as U+FFFD rather
    // than failing the line.
    const std::string line =
        to_json(r).dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
    if (size_ > 0 && size_ + line.size() > max_bytes_) rotate();
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0) {
      throw std::runtime_error(path_ + ": write failed");
    }
    size_ += line.size();
  }
  std::string describe() const override { return "features log " + path_; }

 private:
  // Appends: a restarted perception keeps the lines of the run before it (which the operator may be reading
  // to see why it stopped).
  void open() {
    file_ = std::fopen(path_.c_str(), "a");
    if (!file_) throw std::runtime_error(path_ + ": cannot open the features log for appending");
    const long at = std::ftell(file_);
    size_ = at > 0 ? static_cast<std::uint64_t>(at) : 0;
  }
  // Whole lines only: the file is closed after a complete line, then renamed.
  void rotate() {
    std::fclose(file_);
    file_ = nullptr;
    const std::string older = path_ + ".1";
    if (std::rename(path_.c_str(), older.c_str()) != 0)
      throw std::runtime_error(path_ + ": cannot rotate the features log to " + older);
    open();
  }

  std::string path_;
  std::uint64_t max_bytes_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0;
};

class FanOutSink final : public FeatureSink {
 public:
  explicit FanOutSink(std::vector<std::unique_ptr<FeatureSink>> sinks) : sinks_(std::move(sinks)) {}
  void publish(const FrameReport& r) override {
    for (auto& sink : sinks_)
      sink->publish(r);
  }
  std::string describe() const override {
    std::string d;
    for (const auto& sink : sinks_)
      d += (d.empty() ? "" : ", ") + sink->describe();
    return d.empty() ? "nothing" : d;
  }

 private:
  std::vector<std::unique_ptr<FeatureSink>> sinks_;
};

}  // namespace

FrameReport make_report(const FrameInfo& f, const vision::Features& x,
                        const std::vector<std::string>& names) {
  FrameReport r;
  r.state = x.state;
  FeatureSample& s = r.features;
  s.seq = f.seq;
  s.stamp_ns = f.stamp_ns;
  s.capture_mono_ns = f.capture_mono_ns;
  s.camera_id = f.camera_id;
  s.image_width = static_cast<std::uint32_t>(f.image_width);
  s.image_height = static_cast<std::uint32_t>(f.image_height);
  s.valid = x.valid;
  // The filter's state travels with every sample: a missed frame (valid = false) with detections still in the
  // filter tells the controller the target is still tracked, not lost (control/feature_screen.hpp).
  s.frames_in_filter = static_cast<std::uint32_t>(x.frames_in_filter);
  s.filtered_capture_mono_ns = x.filtered_capture_ns;
  if (!x.valid) return r;
  s.class_id = x.detection.class_id;
  if (s.class_id >= 0 && static_cast<std::size_t>(s.class_id) < names.size())
    (void)s.class_label.assign(names[static_cast<std::size_t>(s.class_id)]);
  s.confidence = x.detection.confidence;
  s.raw_box = x.detection.box;
  s.squared_corners = corner_features(x.squared);
  s.filtered_corners = x.corners;
  return r;
}

void check_class_names(const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (ClassLabel label; !label.assign(names[i])) {
      throw std::runtime_error("detector class " + std::to_string(i) + " '" + names[i] +
                               "': a class name does not fit the Features wire type (" +
                               std::to_string(ClassLabel::max_size) + " characters, no NUL)");
    }
  }
}

nlohmann::ordered_json to_json(const FrameReport& r) {
  const nlohmann::ordered_json features = wire::features_to_json(r.features);
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [key, value] : features.items()) {
    out[key] = value;
    if (key == "valid") out["state"] = std::string(vision::to_string(r.state));
  }
  out["error"] = r.error;
  return out;
}

std::unique_ptr<FeatureSink> make_json_lines_sink(const std::string& path, std::uint64_t max_bytes) {
  return std::make_unique<JsonLinesSink>(path, max_bytes);
}

std::unique_ptr<FeatureSink> make_fan_out_sink(std::vector<std::unique_ptr<FeatureSink>> sinks) {
  return std::make_unique<FanOutSink>(std::move(sinks));
}

}  // namespace ildvs::perception
