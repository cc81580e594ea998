// The real CenterNet (MobileNetV3, COCO) converted by tools/centernet, on real photos from opencv-doc.
// Expected boxes were drawn by hand around the objects in the photos; the detector must find each class with
// an IoU of at least 0.6 against them. A handful of frames only (~150 ms each on 2 cores).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "detector.hpp"
#include "perception_config.hpp"
#include "test_files.hpp"
#include "vision/nms.hpp"

namespace ildvs::perception {
namespace {

DetectorConfig centernet_config() {
  DetectorConfig c;
  c.kind = DetectorConfig::Kind::centernet;
  c.model = centernet_model().string();
  c.names = (repo_config_dir() / "coco.names").string();
  c.class_names = read_class_names(c.names);
  c.input_width = c.input_height = 512;
  c.confidence = 0.3;
  c.threads = 2;
  return c;
}

int class_id(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

// The best IoU of any detection of `cls` with `expected`, and that detection's confidence.
std::pair<double, float> best_match(const std::vector<vision::Detection>& dets, int cls,
                                    const Box& expected) {
  std::pair<double, float> best{0.0, 0.0f};
  for (const auto& d : dets) {
    if (d.class_id == cls && vision::iou(d.box, expected) > best.first)
      best = {vision::iou(d.box, expected), d.confidence};
  }
  return best;
}

std::string dump(const std::vector<vision::Detection>& dets, const std::vector<std::string>& names) {
  std::string s;
  for (const auto& d : dets) {
    char line[160];
    std::snprintf(line, sizeof line, "  %s %.2f (%.0f, %.0f, %.0f, %.0f)\n", names[d.class_id].c_str(),
                  d.confidence, d.box.u_min, d.box.v_min, d.box.u_max, d.box.v_max);
    s += line;
  }
  return s;
}

class CenterNet : public ::testing::Test {
 protected:
  void SetUp() override {
    ILDVS_REQUIRE_FILE(centernet_model());
    ILDVS_REQUIRE_FILE(sample_data_dir() / "messi5.jpg");
    config_ = centernet_config();
    detector_ = make_detector(config_);
  }
  std::vector<vision::Detection> detect(const std::string& photo) {
    const cv::Mat img = cv::imread((sample_data_dir() / photo).string());
    EXPECT_FALSE(img.empty()) << photo;
    DetectorTiming t;
    return detector_->detect(img, t);
  }
  DetectorConfig config_;
  std::unique_ptr<Detector> detector_;
};

TEST_F(CenterNet, FindsThePlayerAndTheBallInMessi5) {
  const auto dets = detect("messi5.jpg");  // 548 x 342
  const auto& names = config_.class_names;
  const auto person = best_match(dets, class_id(names, "person"), {70, 60, 460, 338});
  const auto ball = best_match(dets, class_id(names, "sports ball"), {338, 288, 390, 338});
  std::printf("messi5: person IoU %.2f (%.2f), sports ball IoU %.2f (%.2f)\n", person.first, person.second,
              ball.first, ball.second);
  EXPECT_GE(person.first, 0.6) << dump(dets, names);
  EXPECT_GE(ball.first, 0.6) << dump(dets, names);
  EXPECT_GE(ball.second, 0.5f) << dump(dets, names);
  // Nothing in this photo is a cup, a car or a dog.
  for (const char* absent : {"cup", "car", "dog"}) {
    EXPECT_EQ(best_match(dets, class_id(names, absent), {0, 0, 548, 342}).first, 0.0) << absent << "\n"
                                                                                      << dump(dets, names);
  }
}

TEST_F(CenterNet, FindsTheThrowerInBasketball1) {
  const auto dets = detect("basketball1.png");  // 640 x 480
  const auto& names = config_.class_names;
  const auto person = best_match(dets, class_id(names, "person"), {25, 75, 170, 445});
  std::printf("basketball1: person IoU %.2f (%.2f)\n", person.first, person.second);
  EXPECT_GE(person.first, 0.6) << dump(dets, names);
  EXPECT_GE(person.second, 0.5f) << dump(dets, names);
}

TEST_F(CenterNet, ADetectionIsNeverOutsideTheImage) {
  for (const char* photo : {"messi5.jpg", "basketball1.png"}) {
    const cv::Mat img = cv::imread((sample_data_dir() / photo).string());
    DetectorTiming t;
    for (const auto& d : detector_->detect(img, t)) {
      EXPECT_TRUE(is_valid(d.box));
      EXPECT_GE(d.box.u_min, 0.0);
      EXPECT_GE(d.box.v_min, 0.0);
      EXPECT_LE(d.box.u_max, img.cols);
      EXPECT_LE(d.box.v_max, img.rows);
    }
  }
}

}  // namespace
}  // namespace ildvs::perception
