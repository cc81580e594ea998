// The one configuration schema of ildvs-perception: where frames come from, which detector, which target, the
// feature filter, outputs. Read strictly (unknown keys, wrong types, out-of-range values and inconsistent
// combinations are errors naming the file, line and key); relative paths are relative to the config file.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "config/yaml_config.hpp"
#include "sim/scene_file.hpp"
#include "vision/detector_faults.hpp"
#include "vision/yolo_decode.hpp"

namespace ildvs::perception {

// The simulated camera: the world file (camera + scene, sim/scene_file.hpp) rendered from the end effector's
// pose, measured by the controller (rt/ildvs/status) or fixed.
struct SimSourceConfig {
  std::string scene;    // the world file
  sim::SimWorld world;  // read from `scene` during validation
  enum class PoseFrom { status, fixed } pose_from = PoseFrom::status;
  Pose fixed_base_T_ee;          // pose_from: fixed
  double pose_timeout_s = 0.25;  // a measured pose older than this is not rendered: the frame is an error
};

struct SourceConfig {
  enum class Kind { camera, video, images, sim } kind = Kind::camera;
  std::string device = "/dev/video0";  // camera: V4L2 device path
  std::string path;                    // video: file; images: directory
  int width = 640;                     // camera: requested size and rate
  int height = 480;
  double fps = 30.0;
  bool loop = false;      // video/images: start again at the end instead of stopping
  double pace_fps = 0.0;  // video/images: deliver at most this many frames a second (0: as fast as possible)
  double reopen_period_s = 1.0;  // camera: how often to retry a camera that failed
  SimSourceConfig sim;           // sim (frames at `fps`)
};

struct ColorConfig {
  // HSV in OpenCV's ranges: hue 0..179, saturation and value 0..255. hue_min > hue_max wraps through 0 (red).
  int hue_min = 0, hue_max = 10;
  int sat_min = 120, sat_max = 255;
  int val_min = 70, val_max = 255;
  double min_area_px = 100.0;  // smaller blobs are noise
  std::string class_name = "marker";
};

struct DetectorConfig {
  enum class Kind { centernet, nanodet, yolo, color } kind = Kind::centernet;
  std::string model;                     // centernet, nanodet: frozen .pb; yolo: .weights (darknet) or .onnx
  std::string darknet_cfg;               // yolo darknet: the .cfg
  std::string names;                     // class-names file, one per line (centernet, yolo)
  std::vector<std::string> class_names;  // read from `names` (or the color class) during validation
  vision::YoloLayout layout = vision::YoloLayout::darknet;
  int input_width = 512;  // net input; defaults per kind (centernet 512, nanodet 416, yolo 416)
  int input_height = 512;
  bool letterbox = false;   // yolo: letterbox (v5/v8 default) or stretch (darknet default)
  double confidence = 0.3;  // candidates scoring below are dropped before NMS
  double nms_iou = 0.45;
  int threads = 2;  // OpenCV worker threads: one per core of a 2-core host (docs/benchmarks.md)
  ColorConfig color;
};

struct TargetConfig {
  std::string class_name = "cup";
  int class_id = -1;  // resolved against the detector's class names
  double min_confidence = 0.5;
  int max_misses = 5;
  double min_iou = 0.2;
};

// How boxes reach frames the detector did not see (docs/perception.md, "Detection decoupled from the frame
// rate"). sync: every frame waits for its own detection (features come at the detector's rate). flow: frames
// are published at the source's rate, detection runs in its own thread on the newest frame, and between
// detections sparse optical flow carries the last detected box.
struct TrackingConfig {
  enum class Mode { sync, flow } mode = Mode::sync;
  double min_iou = 0.3;  // flow: a tracked box overlapping its frame's detection less than this is dropped
  int max_coast_frames = 30;      // flow: frames a box may be carried without a detection confirming it
  int max_points = 64;            // flow: corners followed inside the box
  int min_points = 6;             // flow: fewer surviving corners drop the tracked box
  double detector_delay_s = 0.0;  // added to every detection: stands for a slower detector (tests, benches)
};

struct OutputConfig {
  enum class Annotate { none, images, video } annotate = Annotate::none;
  std::string annotate_path;                             // images: a directory; video: an .avi file (MJPG)
  int annotate_every = 1;                                // write every n-th frame
  std::optional<std::array<double, 8>> desired_corners;  // G1..G4 drawn on annotated frames
  std::string features_log;                              // optional JSON-lines log of every published sample
  double features_log_max_mb = 64.0;  // at this size the log becomes FILE.1 (the previous .1 dropped)
};

struct PublishConfig {
  enum class Kind { dds, none } kind = Kind::dds;
  // The DDS settings every ildvs process shares (domain, Cyclone XML, QoS timings: config/dds.yaml, read by
  // shared/dds); empty: the DDS layer's default lookup.
  std::string dds_settings;
};

struct PerceptionConfig {
  std::string file;  // where it was read from
  int camera_id = 0;
  SourceConfig source;
  DetectorConfig detector;
  TargetConfig target;
  int filter_window = 50;
  // Injected detector faults (jitter, dropouts, false positives) for tests and the evaluation's trials; off
  // unless the `faults:` section asks for them.
  vision::DetectorFaults faults;
  TrackingConfig tracking;
  OutputConfig output;
  PublishConfig publish;
  double stats_period_s = 5.0;  // how often latency figures are logged (0: only at exit)
};

// Reads and validates; throws config::ConfigError. Also reads the class-names file (its problems are reported
// against the `detector.names` key) and checks that the target class is one of them.
PerceptionConfig load_perception_config(const std::string& path);
PerceptionConfig parse_perception_config(const std::string& text, const std::string& source_name,
                                         const std::string& base_dir);

// The configuration, defaults included, as YAML that load_perception_config reads back to the same
// configuration (paths absolute), after `header` (a comment): the one printer of this schema (--print-config,
// the start-up log, `ildvs demo`'s generated configs).
std::string config_yaml(const PerceptionConfig& config, const std::string& header);
// config_yaml with the header "effective configuration of ildvs-perception, from <file>".
std::string effective_config_yaml(const PerceptionConfig& config);

// One class name per line; blank lines are errors (they would shift every index after them). Throws
// std::runtime_error naming the file and line.
std::vector<std::string> read_class_names(const std::string& path);

}  // namespace ildvs::perception
