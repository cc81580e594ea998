// The real NanoDet-g (COCO) converted by tools/fetch-models, at 416 (the model's own input) and 320, on the
// photos and hand-drawn boxes of centernet_test.cpp: each class found with an IoU of at least 0.6.
#include <gtest/gtest.h>

#include <fstream>

#include "detection_match.hpp"
#include "detector.hpp"
#include "perception_config.hpp"
#include "test_files.hpp"
#include "vision/nms.hpp"

namespace ildvs::perception {
namespace {

DetectorConfig nanodet_config(int size) {
  DetectorConfig c;
  c.kind = DetectorConfig::Kind::nanodet;
  c.model = nanodet_model(size).string();
  c.names = (repo_config_dir() / "coco.names").string();
  c.class_names = read_class_names(c.names);
  c.input_width = c.input_height = size;
  c.confidence = 0.3;
  c.threads = 2;
  return c;
}

class NanoDet : public RealDetectorTest<::testing::TestWithParam<int>> {
 protected:
  void SetUp() override {
    ILDVS_REQUIRE_FILE(nanodet_model(GetParam()));
    ILDVS_REQUIRE_FILE(sample_data_dir() / "messi5.jpg");
    load(nanodet_config(GetParam()));
  }
};

// Every hand-drawn object found with IoU >= 0.6 at a confidence >= 0.5; no cup, car or dog in messi5.
TEST_P(NanoDet, FindsThePlayerAndTheBallInMessi5AndTheThrowerInBasketball1) {
  const auto& names = config_.class_names;
  const std::string label = "nanodet-" + std::to_string(GetParam()) + " ";
  const auto messi = detect("messi5.jpg");
  const auto [player, ball] = match_messi5(messi, names, label);
  const auto basketball = detect("basketball1.png");
  const auto thrower = match_basketball1(basketball, names, label);
  const std::string all = "messi5:\n" + dump(messi, names) + "basketball1:\n" + dump(basketball, names);
  for (const auto& [match, what] : {std::pair{player, "player"}, {ball, "ball"}, {thrower, "thrower"}}) {
    EXPECT_GE(match.first, 0.6) << what << "\n" << all;
    EXPECT_GE(match.second, 0.5f) << what << "\n" << all;
  }
  expect_no_cup_car_dog_in_messi5(messi, names);
}

TEST_P(NanoDet, ADetectionIsNeverOutsideTheImage) {
  expect_detections_inside_the_photos(*detector_);
}

INSTANTIATE_TEST_SUITE_P(InputSizes, NanoDet, ::testing::Values(416, 320),
                         [](const auto& size) { return "input" + std::to_string(size.param); });

// A graph converted for one input size, configured with another: a load error naming the file, never a
// silently wrong decoding (the heads would not tile the input).
TEST(NanoDetLoad, AGraphOfAnotherInputSizeIsALoadError) {
  ILDVS_REQUIRE_FILE(nanodet_model(320));
  DetectorConfig c = nanodet_config(320);
  c.input_width = c.input_height = 416;
  try {
    make_detector(c);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(c.model + ": "), std::string::npos) << e.what();
  }
}

TEST(NanoDetLoad, AGraphWithoutTheHeadsIsRejected) {
  ILDVS_REQUIRE_FILE(centernet_model());
  DetectorConfig c = nanodet_config(416);
  c.model = centernet_model().string();
  try {
    make_detector(c);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no layer 'PartitionedCall/Add_29'"), std::string::npos) << e.what();
  }
}

// The schema: kind nanodet, its input size (default 416, multiples of 32) and its 80 classes.
class NanoDetConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_.path() / "model.pb") << "x";
    std::ofstream(dir_.path() / "two.names") << "cup\nmouse\n";
    std::filesystem::create_directories(dir_.path() / "frames");
  }
  std::string yaml(const std::string& detector_extra, const std::string& names) const {
    return "source: {kind: images, path: frames}\ndetector: {kind: nanodet, model: model.pb, names: " +
           names + detector_extra + "}\ntarget: {class: cup}\npublish: {kind: none}\n";
  }
  std::string coco() const { return (repo_config_dir() / "coco.names").string(); }
  std::string error_of(const std::string& text) {
    try {
      parse_perception_config(text, "p.yaml", dir_.path().string());
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "(no error)";
  }
  TempDir dir_;
};

TEST_F(NanoDetConfig, DefaultsTo416AndTakesAnotherSize) {
  auto c = parse_perception_config(yaml("", coco()), "p.yaml", dir_.path().string());
  EXPECT_EQ(c.detector.kind, DetectorConfig::Kind::nanodet);
  EXPECT_EQ(c.detector.input_width, 416);
  EXPECT_EQ(c.detector.input_height, 416);
  c = parse_perception_config(yaml(", input_width: 320", coco()), "p.yaml", dir_.path().string());
  EXPECT_EQ(c.detector.input_width, 320);
  EXPECT_EQ(c.detector.input_height, 320);  // square unless told
  // The printer writes what the reader takes back (a 320 graph stays 320).
  const std::string printed = effective_config_yaml(c);
  EXPECT_NE(printed.find("kind: nanodet"), std::string::npos) << printed;
  const auto again = parse_perception_config(printed, "printed.yaml", "/");
  EXPECT_EQ(again.detector.kind, DetectorConfig::Kind::nanodet);
  EXPECT_EQ(again.detector.input_width, 320);
  EXPECT_EQ(again.detector.input_height, 320);
}

TEST_F(NanoDetConfig, BadSizeOrClassCountNamesTheKey) {
  EXPECT_NE(
      error_of(yaml(", input_width: 300", coco())).find("detector.input_width: NanoDet input sizes must"),
      std::string::npos);
  EXPECT_NE(error_of(yaml("", "two.names")).find("detector.names: the NanoDet model has 80 COCO classes"),
            std::string::npos);
}

}  // namespace
}  // namespace ildvs::perception
