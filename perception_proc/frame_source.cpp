#include "frame_source.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <thread>
#include <vector>

#include "pacer.hpp"
#include "sim_source.hpp"

namespace ildvs::perception {
namespace {

namespace fs = std::filesystem;

void stamp(Frame& f) {
  f.stamp_ns = clock::realtime_ns();
  f.capture_mono_ns = clock::monotonic_ns();
}

class CameraSource final : public FrameSource {
 public:
  explicit CameraSource(SourceConfig c) : c_(std::move(c)) {}

  ReadResult read(Frame& f) override {
    f.origin = c_.device;
    f.index = index_++;
    if (!cap_.isOpened()) {
      // Retry on a fixed period rather than spinning; the loop publishes one explicit invalid sample per
      // attempt.
      const std::int64_t now = clock::monotonic_ns();
      const auto period = static_cast<std::int64_t>(c_.reopen_period_s * 1e9);
      if (last_attempt_ns_ != 0 && now - last_attempt_ns_ < period) {
        std::this_thread::sleep_for(std::chrono::nanoseconds(period - (now - last_attempt_ns_)));
      }
      last_attempt_ns_ = clock::monotonic_ns();
      if (!open()) {
        stamp(f);
        return {ReadStatus::error, "camera " + c_.device + ": " + open_error_};
      }
    }
    if (!cap_.read(f.image) || f.image.empty()) {
      cap_.release();
      stamp(f);
      return {ReadStatus::error, "camera " + c_.device + ": no frame (disconnected?); reopening"};
    }
    stamp(f);
    return {ReadStatus::frame, {}};
  }

  std::string describe() const override {
    return "camera " + c_.device + " " + std::to_string(c_.width) + "x" + std::to_string(c_.height) + " @ " +
           std::to_string(c_.fps) + " fps";
  }

 private:
  bool open() {
    std::error_code ec;
    if (!fs::exists(c_.device, ec)) {
      open_error_ = "no such device";
      return false;
    }
    if (!cap_.open(c_.device, cv::CAP_V4L2)) {
      open_error_ = "cannot be opened as a V4L2 capture device";
      return false;
    }
    cap_.set(cv::CAP_PROP_FRAME_WIDTH, c_.width);
    cap_.set(cv::CAP_PROP_FRAME_HEIGHT, c_.height);
    cap_.set(cv::CAP_PROP_FPS, c_.fps);
    // One buffered frame: the newest image, not a queue of old ones, is what servoing needs.
    cap_.set(cv::CAP_PROP_BUFFERSIZE, 1);
    return true;
  }

  SourceConfig c_;
  cv::VideoCapture cap_;
  std::string open_error_;
  std::int64_t last_attempt_ns_ = 0;
  std::uint64_t index_ = 0;
};

class VideoFileSource final : public FrameSource {
 public:
  explicit VideoFileSource(SourceConfig c) : c_(std::move(c)), pacer_(c_.pace_fps) {
    if (!cap_.open(c_.path)) throw std::runtime_error(c_.path + ": cannot be opened as a video");
  }

  ReadResult read(Frame& f) override {
    f.origin = c_.path;
    pacer_.wait();
    bool ok = cap_.read(f.image);
    if (!ok && c_.loop && delivered_ > 0) {
      cap_.set(cv::CAP_PROP_POS_FRAMES, 0);
      ok = cap_.read(f.image);
    }
    stamp(f);
    if (!ok || f.image.empty()) return {ReadStatus::end, {}};
    f.index = index_++;
    ++delivered_;
    return {ReadStatus::frame, {}};
  }

  std::string describe() const override { return "video " + c_.path; }

 private:
  SourceConfig c_;
  Pacer pacer_;
  cv::VideoCapture cap_;
  std::uint64_t index_ = 0;
  std::uint64_t delivered_ = 0;
};

class ImageDirectorySource final : public FrameSource {
 public:
  explicit ImageDirectorySource(SourceConfig c) : c_(std::move(c)), pacer_(c_.pace_fps) {
    static const std::vector<std::string> exts{".jpg", ".jpeg", ".png", ".bmp",
                                               ".ppm", ".pgm",  ".tif", ".tiff"};
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(c_.path, ec)) {
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
      if (e.is_regular_file() && std::find(exts.begin(), exts.end(), ext) != exts.end()) {
        files_.push_back(e.path().string());
      }
    }
    if (ec) throw std::runtime_error(c_.path + ": cannot list directory (" + ec.message() + ")");
    if (files_.empty()) throw std::runtime_error(c_.path + ": no image files (.jpg, .png, ...) in directory");
    std::sort(files_.begin(), files_.end());  // name order is frame order
  }

  ReadResult read(Frame& f) override {
    if (next_ == files_.size()) {
      if (!c_.loop) return {ReadStatus::end, {}};
      next_ = 0;
    }
    pacer_.wait();
    f.origin = files_[next_++];
    f.index = index_++;
    f.image = cv::imread(f.origin, cv::IMREAD_COLOR);
    stamp(f);
    if (f.image.empty()) return {ReadStatus::error, f.origin + ": unreadable or corrupt image"};
    return {ReadStatus::frame, {}};
  }

  std::string describe() const override {
    return "images " + c_.path + " (" + std::to_string(files_.size()) + " files)";
  }

 private:
  SourceConfig c_;
  Pacer pacer_;
  std::vector<std::string> files_;
  std::size_t next_ = 0;
  std::uint64_t index_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> make_frame_source(const SourceConfig& c, const std::string& dds_settings) {
  switch (c.kind) {
    case SourceConfig::Kind::camera:
      return std::make_unique<CameraSource>(c);
    case SourceConfig::Kind::video:
      return std::make_unique<VideoFileSource>(c);
    case SourceConfig::Kind::images:
      return std::make_unique<ImageDirectorySource>(c);
    case SourceConfig::Kind::sim:
      return make_sim_source(c, c.sim.pose_from == SimSourceConfig::PoseFrom::fixed
                                    ? make_fixed_pose_feed(c.sim.fixed_base_T_ee)
                                    : make_status_pose_feed(dds_settings));
  }
  throw std::logic_error("unknown source kind");
}

}  // namespace ildvs::perception
