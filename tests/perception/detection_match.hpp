// Matching a detector's output against boxes drawn by hand on the sample photos (the real-model tests), and
// the checks every real detector gets on them.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <utility>
#include <vector>

#include "detector.hpp"
#include "test_files.hpp"
#include "vision/detection.hpp"

namespace ildvs::perception {

inline int class_id(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
}

// The best IoU of any detection of `cls` with `expected`, and that detection's confidence.
inline std::pair<double, float> best_match(const std::vector<vision::Detection>& dets, int cls,
                                           const Box& expected) {
  std::pair<double, float> best{0.0, 0.0f};
  for (const auto& d : dets) {
    if (d.class_id == cls && vision::iou(d.box, expected) > best.first)
      best = {vision::iou(d.box, expected), d.confidence};
  }
  return best;
}

inline std::string dump(const std::vector<vision::Detection>& dets, const std::vector<std::string>& names) {
  std::string s;
  for (const auto& d : dets) {
    char line[160];
    std::snprintf(line, sizeof line, "  %s %.2f (%.0f, %.0f, %.0f, %.0f)\n", names[d.class_id].c_str(),
                  d.confidence, d.box.u_min, d.box.v_min, d.box.u_max, d.box.v_max);
    s += line;
  }
  return s;
}

// Drawn by hand: messi5.jpg (548 x 342) and basketball1.png (640 x 480) of opencv-doc.
inline constexpr Box kMessiPlayer{70, 60, 460, 338};
inline constexpr Box kMessiBall{338, 288, 390, 338};
inline constexpr Box kBasketballThrower{25, 75, 170, 445};

inline std::vector<vision::Detection> detect_photo(Detector& detector, const std::string& photo) {
  const cv::Mat img = cv::imread((sample_data_dir() / photo).string());
  EXPECT_FALSE(img.empty()) << photo;
  DetectorTiming t;
  return detector.detect(img, t);
}

// The best person and sports-ball matches in messi5.jpg, printed after `label`.
struct Messi5Matches {
  std::pair<double, float> person, ball;
};
inline Messi5Matches match_messi5(const std::vector<vision::Detection>& dets,
                                  const std::vector<std::string>& names, const std::string& label) {
  const Messi5Matches m{best_match(dets, class_id(names, "person"), kMessiPlayer),
                        best_match(dets, class_id(names, "sports ball"), kMessiBall)};
  std::printf("%smessi5: person IoU %.2f (%.2f), sports ball IoU %.2f (%.2f)\n", label.c_str(),
              m.person.first, m.person.second, m.ball.first, m.ball.second);
  return m;
}

// The best person match in basketball1.png (the thrower), printed after `label`.
inline std::pair<double, float> match_basketball1(const std::vector<vision::Detection>& dets,
                                                  const std::vector<std::string>& names,
                                                  const std::string& label) {
  const auto person = best_match(dets, class_id(names, "person"), kBasketballThrower);
  std::printf("%sbasketball1: person IoU %.2f (%.2f)\n", label.c_str(), person.first, person.second);
  return person;
}

// A fixture holding one real detector; the test's SetUp calls load() once the model file is known to exist.
template <class Base = ::testing::Test>
class RealDetectorTest : public Base {
 protected:
  void load(const DetectorConfig& config) {
    config_ = config;
    detector_ = make_detector(config_);
  }
  std::vector<vision::Detection> detect(const std::string& photo) { return detect_photo(*detector_, photo); }
  DetectorConfig config_;
  std::unique_ptr<Detector> detector_;
};

// Nothing in messi5.jpg is a cup, a car or a dog.
inline void expect_no_cup_car_dog_in_messi5(const std::vector<vision::Detection>& dets,
                                            const std::vector<std::string>& names) {
  for (const char* absent : {"cup", "car", "dog"}) {
    EXPECT_EQ(best_match(dets, class_id(names, absent), {0, 0, 548, 342}).first, 0.0) << absent << "\n"
                                                                                      << dump(dets, names);
  }
}

inline void expect_detections_inside_the_photos(Detector& detector) {
  for (const char* photo : {"messi5.jpg", "basketball1.png"}) {
    const cv::Mat img = cv::imread((sample_data_dir() / photo).string());
    DetectorTiming t;
    for (const auto& d : detector.detect(img, t)) {
      EXPECT_TRUE(is_valid(d.box));
      EXPECT_GE(d.box.u_min, 0.0);
      EXPECT_GE(d.box.v_min, 0.0);
      EXPECT_LE(d.box.u_max, img.cols);
      EXPECT_LE(d.box.v_max, img.rows);
    }
  }
}

}  // namespace ildvs::perception
