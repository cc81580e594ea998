#include "annotator.hpp"

#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

namespace ildvs::perception {
namespace {

cv::Point pt(double u, double v) {
  return {static_cast<int>(std::lround(u)), static_cast<int>(std::lround(v))};
}

void label(cv::Mat& img, const std::string& text, cv::Point at, const cv::Scalar& colour) {
  cv::putText(img, text, at + cv::Point(1, 1), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar::all(0), 2,
              cv::LINE_AA);
  cv::putText(img, text, at, cv::FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv::LINE_AA);
}

class ImageDirectoryWriter final : public AnnotationWriter {
 public:
  explicit ImageDirectoryWriter(std::string dir) : dir_(std::move(dir)) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec)
      throw std::runtime_error(dir_ + ": cannot create the annotation directory (" + ec.message() + ")");
  }
  void write(const cv::Mat& img, std::uint64_t seq) override {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06llu.jpg", static_cast<unsigned long long>(seq));
    const std::string path = (std::filesystem::path(dir_) / name).string();
    if (!cv::imwrite(path, img)) throw std::runtime_error(path + ": cannot write annotated frame");
  }

 private:
  std::string dir_;
};

class VideoFileWriter final : public AnnotationWriter {
 public:
  VideoFileWriter(std::string path, double fps) : path_(std::move(path)), fps_(fps) {}
  void write(const cv::Mat& img, std::uint64_t) override {
    if (!writer_.isOpened()) {  // opened on the first frame, when the size is known
      if (!writer_.open(path_, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps_, img.size())) {
        throw std::runtime_error(path_ + ": cannot open for writing as MJPG video");
      }
      size_ = img.size();
    }
    if (img.size() != size_) throw std::runtime_error(path_ + ": frame size changed mid-video");
    writer_.write(img);
  }

 private:
  std::string path_;
  double fps_;
  cv::VideoWriter writer_;
  cv::Size size_;
};

}  // namespace

void draw_annotation(cv::Mat& img, const std::vector<vision::Detection>& dets,
                     const std::vector<std::string>& names, const FrameReport& report,
                     const std::optional<std::array<double, 8>>& desired) {
  const FeatureSample& s = report.features;
  const cv::Scalar grey(180, 180, 180), yellow(0, 220, 255), green(60, 220, 60), red(40, 40, 240),
      blue(255, 140, 40), white(255, 255, 255);
  for (const auto& d : dets) {
    cv::rectangle(img, pt(d.box.u_min, d.box.v_min), pt(d.box.u_max, d.box.v_max), grey, 1, cv::LINE_AA);
    const std::string name = d.class_id >= 0 && static_cast<std::size_t>(d.class_id) < names.size()
                                 ? names[d.class_id]
                                 : std::to_string(d.class_id);
    char text[96];
    std::snprintf(text, sizeof text, "%s %.2f", name.c_str(), d.confidence);
    label(img, text, pt(d.box.u_min + 2, d.box.v_min + 14), grey);
  }
  if (s.valid) {
    const Box& b = s.raw_box;
    cv::rectangle(img, pt(b.u_min, b.v_min), pt(b.u_max, b.v_max), yellow, 2, cv::LINE_AA);
    const auto& q = s.squared_corners;
    cv::rectangle(img, pt(q[0], q[1]), pt(q[4], q[5]), green, 1, cv::LINE_AA);
  }
  const auto& c = s.filtered_corners;
  for (int i = 0; i < 4 && (s.valid || s.frames_in_filter > 0); ++i) {
    const cv::Point p = pt(c[2 * i], c[2 * i + 1]);
    cv::circle(img, p, 4, red, cv::FILLED, cv::LINE_AA);
    label(img, "C" + std::to_string(i + 1), p + cv::Point(5, -5), red);
    if (desired)
      cv::arrowedLine(img, p, pt((*desired)[2 * i], (*desired)[2 * i + 1]), white, 1, cv::LINE_AA, 0, 0.05);
  }
  if (desired) {
    for (int i = 0; i < 4; ++i) {
      const cv::Point g = pt((*desired)[2 * i], (*desired)[2 * i + 1]);
      const cv::Point next = pt((*desired)[2 * ((i + 1) % 4)], (*desired)[2 * ((i + 1) % 4) + 1]);
      cv::line(img, g, next, blue, 1, cv::LINE_AA);
      cv::drawMarker(img, g, blue, cv::MARKER_CROSS, 10, 2);
      label(img, "G" + std::to_string(i + 1), g + cv::Point(5, 14), blue);
    }
  }
  char status[160];
  std::snprintf(status, sizeof status, "#%llu %.*s%s%s  filter %u", static_cast<unsigned long long>(s.seq),
                static_cast<int>(vision::to_string(report.state).size()),
                vision::to_string(report.state).data(), s.valid ? " " : "",
                s.valid ? std::string(s.class_label.view()).c_str() : "", s.frames_in_filter);
  label(img, status, {8, 18}, s.valid ? green : red);
  if (!report.error.empty()) label(img, report.error.substr(0, 80), {8, 36}, red);
}

std::unique_ptr<AnnotationWriter> make_annotation_writer(const OutputConfig& o, double fps) {
  switch (o.annotate) {
    case OutputConfig::Annotate::none:
      return nullptr;
    case OutputConfig::Annotate::images:
      return std::make_unique<ImageDirectoryWriter>(o.annotate_path);
    case OutputConfig::Annotate::video:
      return std::make_unique<VideoFileWriter>(o.annotate_path, fps);
  }
  return nullptr;
}

}  // namespace ildvs::perception
