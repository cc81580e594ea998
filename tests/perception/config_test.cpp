#include <gtest/gtest.h>

#include <fstream>

#include "perception_config.hpp"
#include "support/same_fields.hpp"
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
  EXPECT_NE(effective_config_yaml(c).find("class: mouse  # id 1"), std::string::npos)
      << effective_config_yaml(c);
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
  EXPECT_NE(effective_config_yaml(c).find("tracking:\n  mode: flow\n  min_iou: 0.4"), std::string::npos)
      << effective_config_yaml(c);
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

#define NF(x) ILDVS_NUMBER_FIELD(a, b, x)
#define TF(x) ILDVS_TEXT_FIELD(a, b, x)

// Every field the schema reads, read from two files.
void expect_same(const PerceptionConfig& a, const PerceptionConfig& b) {
  test::expect_same_numbers({NF(camera_id), NF(source.kind), NF(source.width), NF(source.height),
                             NF(source.fps), NF(source.loop), NF(source.pace_fps), NF(source.reopen_period_s),
                             NF(source.sim.pose_from), NF(source.sim.pose_timeout_s), NF(detector.kind),
                             NF(detector.layout)});
  test::expect_same_numbers({NF(detector.input_width), NF(detector.input_height), NF(detector.letterbox),
                             NF(detector.confidence), NF(detector.nms_iou), NF(detector.threads),
                             NF(detector.color.hue_min), NF(detector.color.hue_max),
                             NF(detector.color.sat_min), NF(detector.color.sat_max),
                             NF(detector.color.val_min), NF(detector.color.val_max)});
  test::expect_same_numbers({NF(detector.color.min_area_px), NF(target.class_id), NF(target.min_confidence),
                             NF(target.max_misses), NF(target.min_iou), NF(filter_window),
                             NF(faults.corner_jitter_px), NF(faults.aspect_jitter),
                             NF(faults.dropout_probability), NF(faults.false_positive_probability),
                             NF(faults.seed), NF(tracking.mode)});
  test::expect_same_numbers({NF(tracking.min_iou), NF(tracking.max_coast_frames), NF(tracking.max_points),
                             NF(tracking.min_points), NF(tracking.detector_delay_s), NF(output.annotate),
                             NF(output.annotate_every), NF(publish.kind), NF(stats_period_s)});
  test::expect_same_texts({TF(source.device), TF(source.path), TF(source.sim.scene), TF(detector.model),
                           TF(detector.darknet_cfg), TF(detector.names), TF(detector.color.class_name),
                           TF(target.class_name), TF(output.annotate_path), TF(output.features_log),
                           TF(publish.dds_settings)});
  EXPECT_EQ(a.detector.class_names, b.detector.class_names);
  EXPECT_EQ(a.output.desired_corners, b.output.desired_corners);
}

// The printed text after its header line (which names the file it was read from).
std::string body(const std::string& printed) {
  return printed.substr(printed.find('\n'));
}

// What the printer writes, the reader reads back to the same configuration (every source and detector kind).
TEST_F(PerceptionConfigTest, ThePrintedConfigReadsBackTheSame) {
  std::ofstream(dir_.path() / "model.onnx") << "x";
  std::ofstream(dir_.path() / "clip.avi") << "x";
  const std::vector<std::string> configs = {
      std::string(kYolo) + "tracking: {mode: flow, min_iou: 0.4, max_coast_frames: 12}\nfilter_window: 7\n",
      "source: {kind: video, path: clip.avi, loop: true, pace_fps: 12.5}\n"
      "detector: {kind: yolo, layout: yolov8, model: model.onnx, names: classes.names, input_width: 320,"
      " input_height: 256, resize: stretch, threads: 3, nms_iou: 0.5}\n"
      "target: {class: cup, min_confidence: 0.6, max_misses: 9, min_iou: 0.1}\n"
      "output: {annotate: video, annotate_path: out.avi, annotate_every: 3, desired_corners: [1, 2, 3, 4, 5, "
      "6, 7,"
      " 8], features_log: log.jsonl}\n"
      "faults: {corner_jitter_px: 2, aspect_jitter: 0.1, dropout_probability: 0.2, seed: 99}\n"
      "publish: {kind: none}\nstats_period_s: 0\ncamera_id: 3\n",
      "source: {kind: camera, device: /dev/video7, width: 320, height: 240, fps: 60, reopen_period_s: 0.5}\n"
      "detector: {kind: color, confidence: 0.5, color: {hue_min: 170, hue_max: 8, sat_min: 10, val_max: 200,"
      " min_area_px: 50, class_name: red_marker}}\n"
      "target: {class: red_marker}\n",
  };
  for (const auto& yaml : configs) {
    SCOPED_TRACE(yaml);
    const PerceptionConfig first = parse(yaml);
    const std::string printed = effective_config_yaml(first);
    const PerceptionConfig second =
        parse_perception_config(printed, "printed.yaml", "/nowhere");  // paths absolute
    expect_same(first, second);
    EXPECT_EQ(body(effective_config_yaml(second)), body(printed));
  }
}

TEST_F(PerceptionConfigTest, TheShippedSimConfigReadsBackTheSame) {
  const PerceptionConfig first = load_perception_config((repo_config_dir() / "perception-sim.yaml").string());
  EXPECT_EQ(first.source.sim.scene, (repo_config_dir() / "sim/mouse.yaml").string());
  const std::string printed = effective_config_yaml(first);
  const PerceptionConfig second = parse_perception_config(printed, "printed.yaml", "/nowhere");
  expect_same(first, second);
  EXPECT_EQ(body(effective_config_yaml(second)), body(printed));
}

TEST_F(PerceptionConfigTest, TheShippedDefaultConfigIsValidOnceTheModelIsFetched) {
  ILDVS_REQUIRE_FILE(nanodet_model(416));
  const PerceptionConfig c = load_perception_config((repo_config_dir() / "perception.yaml").string());
  EXPECT_EQ(c.detector.kind, DetectorConfig::Kind::nanodet);
  EXPECT_TRUE(std::filesystem::equivalent(c.detector.model, nanodet_model(416))) << c.detector.model;
  EXPECT_EQ(c.detector.input_width, 416);
  EXPECT_EQ(c.tracking.mode, TrackingConfig::Mode::flow);
  EXPECT_EQ(c.target.class_name, "cup");
  EXPECT_EQ(c.target.class_id, 41);  // COCO index of cup
  // Its effective config reads back the same.
  const PerceptionConfig again = parse_perception_config(effective_config_yaml(c), "printed.yaml", "/");
  expect_same(c, again);
  EXPECT_EQ(body(effective_config_yaml(again)), body(effective_config_yaml(c)));
}

}  // namespace
}  // namespace ildvs::perception
