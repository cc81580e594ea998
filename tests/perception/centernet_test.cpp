// The real CenterNet (MobileNetV3, COCO) converted by tools/models, on real photos from opencv-doc.
// Expected boxes were drawn by hand around the objects in the photos; the detector must find each class with
// an IoU of at least 0.6 against them. A handful of frames only (~150 ms each on 2 cores).
#include <gtest/gtest.h>

#include "detection_match.hpp"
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

class CenterNet : public RealDetectorTest<> {
 protected:
  void SetUp() override {
    ILDVS_REQUIRE_FILE(centernet_model());
    ILDVS_REQUIRE_FILE(sample_data_dir() / "messi5.jpg");
    load(centernet_config());
  }
};

TEST_F(CenterNet, FindsThePlayerAndTheBallInMessi5) {
  const auto dets = detect("messi5.jpg");  // 548 x 342
  const auto& names = config_.class_names;
  const auto [person, ball] = match_messi5(dets, names, "");
  EXPECT_GE(person.first, 0.6) << dump(dets, names);
  EXPECT_GE(ball.first, 0.6) << dump(dets, names);
  EXPECT_GE(ball.second, 0.5f) << dump(dets, names);
  expect_no_cup_car_dog_in_messi5(dets, names);
}

TEST_F(CenterNet, FindsTheThrowerInBasketball1) {
  const auto dets = detect("basketball1.png");  // 640 x 480
  const auto& names = config_.class_names;
  const auto person = match_basketball1(dets, names, "");
  EXPECT_GE(person.first, 0.6) << dump(dets, names);
  EXPECT_GE(person.second, 0.5f) << dump(dets, names);
}

TEST_F(CenterNet, ADetectionIsNeverOutsideTheImage) {
  expect_detections_inside_the_photos(*detector_);
}

}  // namespace
}  // namespace ildvs::perception
