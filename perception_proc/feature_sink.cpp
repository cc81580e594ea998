#include "feature_sink.hpp"

#include <cstdio>
#include <stdexcept>

#include "core/box_features.hpp"

namespace ildvs::perception {
namespace {

class JsonLinesSink final : public FeatureSink {
 public:
  explicit JsonLinesSink(std::string path) : path_(std::move(path)), file_(std::fopen(path_.c_str(), "w")) {
    if (!file_) throw std::runtime_error(path_ + ": cannot open the features log for writing");
  }
  ~JsonLinesSink() override { std::fclose(file_); }
  JsonLinesSink(const JsonLinesSink&) = delete;
  JsonLinesSink& operator=(const JsonLinesSink&) = delete;

  void publish(const FeatureSample& s) override {
    const std::string line = to_json(s) + "\n";
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0) {
      throw std::runtime_error(path_ + ": write failed");
    }
  }
  std::string describe() const override { return "features log " + path_; }

 private:
  std::string path_;
  std::FILE* file_;
};

class FanOutSink final : public FeatureSink {
 public:
  explicit FanOutSink(std::vector<std::unique_ptr<FeatureSink>> sinks) : sinks_(std::move(sinks)) {}
  void publish(const FeatureSample& s) override {
    for (auto& sink : sinks_)
      sink->publish(s);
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

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

template <std::size_t N>
std::string json_array(const std::array<double, N>& a) {
  std::string out = "[";
  for (std::size_t i = 0; i < N; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%.3f", i ? "," : "", a[i]);
    out += buf;
  }
  return out + "]";
}

}  // namespace

FeatureSample make_sample(const FrameInfo& f, const vision::Features& x,
                          const std::vector<std::string>& names) {
  FeatureSample s;
  s.seq = f.seq;
  s.stamp_ns = f.stamp_ns;
  s.capture_mono_ns = f.capture_mono_ns;
  s.camera_id = f.camera_id;
  s.image_width = static_cast<std::uint32_t>(f.image_width);
  s.image_height = static_cast<std::uint32_t>(f.image_height);
  s.state = x.state;
  s.valid = x.valid;
  // The filter's state travels with every sample: a missed frame (valid = false) with detections still in the
  // filter tells the controller the target is still tracked, not lost (control/feature_screen.hpp).
  s.frames_in_filter = static_cast<std::uint32_t>(x.frames_in_filter);
  s.filtered_capture_mono_ns = x.filtered_capture_ns;
  if (!x.valid) return s;
  s.class_id = x.detection.class_id;
  if (s.class_id >= 0 && static_cast<std::size_t>(s.class_id) < names.size())
    s.class_label = names[s.class_id];
  s.confidence = x.detection.confidence;
  const Box& b = x.detection.box;
  s.raw_box = {b.u_min, b.v_min, b.u_max, b.v_max};
  const CornerFeatures sq = corner_features(x.squared);
  for (int i = 0; i < 8; ++i) {
    s.squared_corners[static_cast<std::size_t>(i)] = sq(i);
    s.filtered_corners[static_cast<std::size_t>(i)] = x.corners(i);
  }
  return s;
}

std::string to_json(const FeatureSample& s) {
  char head[256];
  std::snprintf(head, sizeof head,
                "{\"seq\":%llu,\"stamp_ns\":%lld,\"capture_mono_ns\":%lld,\"camera_id\":%u,\"image\":[%u,%u],"
                "\"valid\":%s,\"state\":\"%.*s\",\"class_id\":%d,\"confidence\":%.4f,",
                static_cast<unsigned long long>(s.seq), static_cast<long long>(s.stamp_ns),
                static_cast<long long>(s.capture_mono_ns), s.camera_id, s.image_width, s.image_height,
                s.valid ? "true" : "false", static_cast<int>(vision::to_string(s.state).size()),
                vision::to_string(s.state).data(), s.class_id, s.confidence);
  return std::string(head) + "\"class_label\":" + json_string(s.class_label) +
         ",\"raw_box\":" + json_array(s.raw_box) + ",\"squared_corners\":" + json_array(s.squared_corners) +
         ",\"filtered_corners\":" + json_array(s.filtered_corners) +
         ",\"frames_in_filter\":" + std::to_string(s.frames_in_filter) +
         ",\"filtered_capture_mono_ns\":" + std::to_string(s.filtered_capture_mono_ns) +
         ",\"tracked\":" + (s.tracked ? "true" : "false") + ",\"error\":" + json_string(s.error) + "}";
}

std::unique_ptr<FeatureSink> make_json_lines_sink(const std::string& path) {
  return std::make_unique<JsonLinesSink>(path);
}

std::unique_ptr<FeatureSink> make_fan_out_sink(std::vector<std::unique_ptr<FeatureSink>> sinks) {
  return std::make_unique<FanOutSink>(std::move(sinks));
}

}  // namespace ildvs::perception
