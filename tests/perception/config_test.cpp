#include <gtest/gtest.h>

#include <fstream>

#include "perception_config.hpp"
#include "test_files.hpp"

namespace ildvs::perception {
namespace {

class PerceptionConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_.path() / "classes.names") << "cup\nmouse\n";
    std::ofstream(dir_.path() / "model.weights") << "x";
    std::ofstream(dir_.path() / "model.cfg") << "x";
    std::filesystem::create_directories(dir_.path() / "frames");
  }
  PerceptionConfig parse(const std::string& yaml) {
    return parse_perception_config(yaml, "perception.yaml", dir_.path().string());
  }
  // The message of the ConfigError that parsing `yaml` throws.
  std::string error_of(const std::string& yaml) {
    try {
      parse(yaml);
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "(no error)";
  }
  TempDir dir_;
};

constexpr const char* kYolo =
    "source: {kind: images, path: frames}\n"
    "detector:\n"
    "  kind: yolo\n"
    "  layout: darknet\n"
    "  model: model.weights\n"
    "  darknet_cfg: model.cfg\n"
    "  names: classes.names\n"
    "target: {class: mouse}\n";

TEST_F(PerceptionConfigTest, ReadsAYoloConfigWithDefaultsAndResolvesPathsAgainstTheConfigDirectory) {
  const PerceptionConfig c = parse(kYolo);
  EXPECT_EQ(c.source.kind, SourceConfig::Kind::images);
  EXPECT_EQ(c.source.path, (dir_.path() / "frames").string());
  EXPECT_EQ(c.detector.model, (dir_.path() / "model.weights").string());
  EXPECT_EQ(c.detector.class_names, (std::vector<std::string>{"cup", "mouse"}));
  EXPECT_EQ(c.detector.input_width, 416);  // darknet default
  EXPECT_FALSE(c.detector.letterbox);      // darknet resizes by stretching
  EXPECT_EQ(c.target.class_id, 1);
  EXPECT_EQ(c.filter_window, 50);
  EXPECT_EQ(c.publish.kind, PublishConfig::Kind::dds);
  EXPECT_NE(describe(c).find("class: mouse (id 1)"), std::string::npos) << describe(c);
}

TEST_F(PerceptionConfigTest, TrackingDefaultsToSyncAndReadsTheFlowSection) {
  EXPECT_EQ(parse(kYolo).tracking.mode, TrackingConfig::Mode::sync);
  const PerceptionConfig c =
      parse(std::string(kYolo) +
            "tracking: {mode: flow, min_iou: 0.4, max_coast_frames: 12, max_points: 40, "
            "min_points: 5}\n");
  EXPECT_EQ(c.tracking.mode, TrackingConfig::Mode::flow);
  EXPECT_DOUBLE_EQ(c.tracking.min_iou, 0.4);
  EXPECT_EQ(c.tracking.max_coast_frames, 12);
  EXPECT_EQ(c.tracking.max_points, 40);
  EXPECT_EQ(c.tracking.min_points, 5);
  EXPECT_NE(describe(c).find("tracking:\n  mode: flow\n  min_iou: 0.4"), std::string::npos) << describe(c);
  EXPECT_NE(error_of(std::string(kYolo) + "tracking: {mode: kcf}\n").find("perception.yaml:9: tracking.mode"),
            std::string::npos)
      << error_of(std::string(kYolo) + "tracking: {mode: kcf}\n");
  EXPECT_NE(error_of(std::string(kYolo) + "tracking: {mode: flow, coast: 3}\n").find("tracking.coast"),
            std::string::npos);
  EXPECT_NE(error_of(std::string(kYolo) + "tracking: {mode: flow, max_points: 8, min_points: 9}\n")
                .find("tracking.min_points: is above tracking.max_points"),
            std::string::npos)
      << error_of(std::string(kYolo) + "tracking: {mode: flow, max_points: 8, min_points: 9}\n");
}

TEST_F(PerceptionConfigTest, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(error_of(std::string(kYolo) + "filter_window: 0\n"),
            "perception.yaml:9: filter_window: 0 is out of range [1, 512]");
  EXPECT_EQ(error_of(std::string(kYolo) + "fliter_window: 10\n"),
            "perception.yaml:9: fliter_window: unknown key");
  std::string bad_class = kYolo;
  bad_class.replace(bad_class.find("class: mouse"), 12, "class: cat");
  EXPECT_EQ(error_of(bad_class),
            "perception.yaml:8: target.class: 'cat' is not a class of the detector (see " +
                (dir_.path() / "classes.names").string() + ")");
  std::string missing_model = kYolo;
  missing_model.replace(missing_model.find("model.weights"), 13, "gone.weights");
  EXPECT_EQ(error_of(missing_model), "perception.yaml:5: detector.model: '" +
                                         (dir_.path() / "gone.weights").string() +
                                         "' does not exist or is not a file");
}

TEST_F(PerceptionConfigTest, InconsistentCombinationsAreRejected) {
  std::ofstream(dir_.path() / "model.onnx") << "x";
  std::string onnx_darknet = kYolo;
  onnx_darknet.replace(onnx_darknet.find("model.weights"), 13, "model.onnx");
  EXPECT_NE(error_of(onnx_darknet).find("detector.model: layout darknet needs Darknet .weights"),
            std::string::npos);
  std::string v8_weights = kYolo;
  v8_weights.replace(v8_weights.find("layout: darknet"), 15, "layout: yolov8");
  EXPECT_NE(error_of(v8_weights).find("layout yolov8 needs an ONNX export"), std::string::npos);
  EXPECT_NE(error_of(std::string(kYolo) + "detector_typo: 1\n").find("unknown key"), std::string::npos);
  const std::string low_target = std::string(kYolo).replace(std::string(kYolo).find("{class: mouse}"), 14,
                                                            "{class: mouse, min_confidence: 0.1}");
  EXPECT_NE(error_of(low_target).find("target.min_confidence: is below detector.confidence"),
            std::string::npos);
}

TEST_F(PerceptionConfigTest, ClassNamesWithABlankLineInsideAreRejected) {
  std::ofstream(dir_.path() / "classes.names") << "cup\n\nmouse\n";
  EXPECT_NE(error_of(kYolo).find("classes.names:2: blank line inside the class list"), std::string::npos)
      << error_of(kYolo);
}

TEST_F(PerceptionConfigTest, ColorDetectorNeedsNoModelAndWrapsHue) {
  const PerceptionConfig c = parse(
      "source: {kind: camera, device: /dev/video7, width: 320, height: 240, fps: 60}\n"
      "detector: {kind: color, confidence: 0.5, color: {hue_min: 170, hue_max: 8, class_name: red_marker}}\n"
      "target: {class: red_marker}\n"
      "publish: {kind: none}\n");
  EXPECT_EQ(c.detector.class_names, std::vector<std::string>{"red_marker"});
  EXPECT_EQ(c.source.device, "/dev/video7");
  EXPECT_EQ(c.detector.color.hue_min, 170);
  EXPECT_EQ(c.target.class_id, 0);
  EXPECT_NE(
      error_of(
          "source: {kind: camera}\ndetector: {kind: color, color: {sat_min: 300}}\ntarget: {class: marker}\n")
          .find("detector.color.sat_min: 300 is out of range [0, 255]"),
      std::string::npos);
}

TEST_F(PerceptionConfigTest, TheShippedDefaultConfigIsValidOnceTheModelIsFetched) {
  ILDVS_REQUIRE_FILE(centernet_model());
  const PerceptionConfig c = load_perception_config((repo_config_dir() / "perception.yaml").string());
  EXPECT_EQ(c.detector.kind, DetectorConfig::Kind::centernet);
  EXPECT_EQ(c.target.class_name, "cup");
  EXPECT_EQ(c.target.class_id, 41);  // COCO index of cup
}

}  // namespace
}  // namespace ildvs::perception
