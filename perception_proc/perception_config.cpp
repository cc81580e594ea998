#include "perception_config.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "config/detector_faults_section.hpp"
#include "config/yaml_print.hpp"
#include "fileio/read_file.hpp"

namespace ildvs::perception {
namespace {

namespace fs = std::filesystem;
using config::Node;

constexpr names::EnumName<SourceConfig::Kind> kSourceKinds[] = {{SourceConfig::Kind::camera, "camera"},
                                                                {SourceConfig::Kind::video, "video"},
                                                                {SourceConfig::Kind::images, "images"},
                                                                {SourceConfig::Kind::sim, "sim"}};
constexpr names::EnumName<SimSourceConfig::PoseFrom> kPoseFrom[] = {
    {SimSourceConfig::PoseFrom::status, "status"}, {SimSourceConfig::PoseFrom::fixed, "fixed"}};
constexpr names::EnumName<DetectorConfig::Kind> kDetectorKinds[] = {
    {DetectorConfig::Kind::centernet, "centernet"},
    {DetectorConfig::Kind::nanodet, "nanodet"},
    {DetectorConfig::Kind::yolo, "yolo"},
    {DetectorConfig::Kind::color, "color"}};
constexpr names::EnumName<bool> kResize[] = {{true, "letterbox"},
                                             {false, "stretch"}};  // DetectorConfig::letterbox
constexpr names::EnumName<TrackingConfig::Mode> kTrackingModes[] = {{TrackingConfig::Mode::sync, "sync"},
                                                                    {TrackingConfig::Mode::flow, "flow"}};
constexpr names::EnumName<OutputConfig::Annotate> kAnnotate[] = {{OutputConfig::Annotate::none, "none"},
                                                                 {OutputConfig::Annotate::images, "images"},
                                                                 {OutputConfig::Annotate::video, "video"}};
constexpr names::EnumName<PublishConfig::Kind> kPublishKinds[] = {{PublishConfig::Kind::dds, "dds"},
                                                                  {PublishConfig::Kind::none, "none"}};

// A path that must name an existing regular file (models, names) or directory.
std::string existing(const Node& n, std::string_view key, bool directory = false) {
  const std::string p = n.path(key);
  std::error_code ec;
  const bool ok = directory ? fs::is_directory(p, ec) : fs::is_regular_file(p, ec);
  if (!ok)
    n.fail(key, "'" + p + "' " + (directory ? "is not a directory" : "does not exist or is not a file"));
  return p;
}

SimSourceConfig read_sim(const Node& n) {
  SimSourceConfig c;
  c.scene = existing(n, "scene");
  c.world = sim::load_sim_world(c.scene);  // its errors name its own file, line and key
  c.pose_from = n.enumeration_or("pose_from", c.pose_from, kPoseFrom);
  if (c.pose_from == SimSourceConfig::PoseFrom::fixed) c.fixed_base_T_ee = n.pose("fixed_pose");
  c.pose_timeout_s = n.number_or("pose_timeout_s", c.pose_timeout_s, 0.005, 60.0);
  return c;
}

SourceConfig read_source(const Node& n) {
  SourceConfig s;
  s.kind = n.enumeration("kind", kSourceKinds);
  if (s.kind == SourceConfig::Kind::sim) {
    s.fps = n.number_or("fps", s.fps, 1.0, 1000.0);
    s.sim = read_sim(n);
    s.width = s.sim.world.camera.intrinsics.width;
    s.height = s.sim.world.camera.intrinsics.height;
  } else if (s.kind == SourceConfig::Kind::camera) {
    // The device is checked when opened, not here: a camera may be plugged in after start-up.
    s.device = n.get_or<std::string>("device", s.device);
    s.width = n.integer_or("width", s.width, 16, 8192);
    s.height = n.integer_or("height", s.height, 16, 8192);
    s.fps = n.number_or("fps", s.fps, 1.0, 1000.0);
    s.reopen_period_s = n.number_or("reopen_period_s", s.reopen_period_s, 0.05, 60.0);
  } else {
    s.path = existing(n, "path", s.kind == SourceConfig::Kind::images);
    s.loop = n.get_or<bool>("loop", s.loop);
    s.pace_fps = n.number_or("pace_fps", s.pace_fps, 0.0, 1000.0);
  }
  return s;
}

ColorConfig read_color(const Node& n) {
  ColorConfig c;
  c.hue_min = n.integer_or("hue_min", c.hue_min, 0, 179);
  c.hue_max = n.integer_or("hue_max", c.hue_max, 0, 179);
  c.sat_min = n.integer_or("sat_min", c.sat_min, 0, 255);
  c.sat_max = n.integer_or("sat_max", c.sat_max, 0, 255);
  c.val_min = n.integer_or("val_min", c.val_min, 0, 255);
  c.val_max = n.integer_or("val_max", c.val_max, 0, 255);
  if (c.sat_min > c.sat_max) n.fail("sat_min", "must not exceed sat_max");
  if (c.val_min > c.val_max) n.fail("val_min", "must not exceed val_max");
  c.min_area_px = n.number_or("min_area_px", c.min_area_px, 1.0, 1e8);
  c.class_name = n.get_or<std::string>("class_name", c.class_name);
  if (c.class_name.empty()) n.fail("class_name", "must not be empty");
  return c;
}

DetectorConfig read_detector(const Node& n) {
  DetectorConfig d;
  d.kind = n.enumeration("kind", kDetectorKinds);
  d.confidence = n.number_or("confidence", d.confidence, 0.0, 1.0);
  if (d.kind == DetectorConfig::Kind::color) {
    d.color = n.has("color") ? read_color(n.child("color")) : ColorConfig{};
    d.class_names = {d.color.class_name};
    return d;
  }
  d.model = existing(n, "model");
  d.names = existing(n, "names");
  try {
    d.class_names = read_class_names(d.names);
  } catch (const std::runtime_error& e) {
    n.fail("names", e.what());
  }
  d.nms_iou = n.number_or("nms_iou", d.nms_iou, 0.0, 1.0);
  d.threads = n.integer_or("threads", d.threads, 1, 64);
  if (d.kind == DetectorConfig::Kind::yolo) {
    d.layout = n.enumeration("layout", vision::yolo_layout_names);
    const bool onnx = d.model.size() >= 5 && d.model.compare(d.model.size() - 5, 5, ".onnx") == 0;
    if (d.layout == vision::YoloLayout::darknet) {
      if (onnx) n.fail("model", "layout darknet needs Darknet .weights, not an ONNX file");
      d.darknet_cfg = existing(n, "darknet_cfg");
    } else if (!onnx) {
      n.fail("model", "layout " + config::name_of(d.layout, vision::yolo_layout_names) +
                          " needs an ONNX export (.onnx)");
    }
    const int default_size = d.layout == vision::YoloLayout::darknet ? 416 : 640;
    d.input_width = n.integer_or("input_width", default_size, 32, 4096);
    d.input_height = n.integer_or("input_height", default_size, 32, 4096);
    if (d.input_width % 32 || d.input_height % 32)
      n.fail("input_width", "YOLO input sizes must be multiples of 32");
    // Each layout's own resizing by default: darknet stretches, the v5/v8 exports letterbox.
    d.letterbox = n.enumeration_or("resize", d.layout != vision::YoloLayout::darknet, kResize);
  } else if (d.kind == DetectorConfig::Kind::nanodet) {
    // The converted graph has the fixed input it was converted for (tools/fetch-models: 416 and 320); the
    // detector checks the heads against it when it loads.
    d.input_width = n.integer_or("input_width", 416, 32, 4096);
    d.input_height = n.integer_or("input_height", d.input_width, 32, 4096);
    if (d.input_width % 32 || d.input_height % 32)
      n.fail("input_width", "NanoDet input sizes must be multiples of 32 (its coarsest stride)");
    if (d.class_names.size() != 80) {
      n.fail("names", "the NanoDet model has 80 COCO classes, '" + d.names + "' lists " +
                          std::to_string(d.class_names.size()));
    }
  } else {
    // The converted CenterNet graph has a fixed 512 x 512 input (see tools/models/tfjs_to_frozen_pb.py).
    d.input_width = d.input_height = 512;
    if (d.class_names.size() != 80) {
      n.fail("names", "the CenterNet model has 80 COCO classes, '" + d.names + "' lists " +
                          std::to_string(d.class_names.size()));
    }
  }
  return d;
}

TargetConfig read_target(const Node& n, const std::vector<std::string>& names,
                         const std::string& names_file) {
  TargetConfig t;
  t.class_name = n.get<std::string>("class");
  const auto it = std::find(names.begin(), names.end(), t.class_name);
  if (it == names.end()) {
    n.fail("class", "'" + t.class_name + "' is not a class of the detector" +
                        (names_file.empty() ? " (color detector class '" + names.front() + "')"
                                            : " (see " + names_file + ")"));
  }
  t.class_id = static_cast<int>(it - names.begin());
  t.min_confidence = n.number_or("min_confidence", t.min_confidence, 0.0, 1.0);
  t.max_misses = n.integer_or("max_misses", t.max_misses, 1, 10000);
  t.min_iou = n.number_or("min_iou", t.min_iou, 0.0, 1.0);
  return t;
}

OutputConfig read_output(const Node& n) {
  OutputConfig o;
  o.annotate = n.enumeration_or("annotate", o.annotate, kAnnotate);
  if (o.annotate != OutputConfig::Annotate::none) {
    o.annotate_path = n.path("annotate_path");
    o.annotate_every = n.integer_or("annotate_every", o.annotate_every, 1, 1000000);
  }
  if (n.has("desired_corners")) {
    const auto v = n.numbers("desired_corners", 8);
    std::array<double, 8> g{};
    std::copy(v.begin(), v.end(), g.begin());
    o.desired_corners = g;
  }
  o.features_log = n.path_or("features_log", o.features_log);
  o.features_log_max_mb = n.number_or("features_log_max_mb", o.features_log_max_mb, 0.001, 1e6);
  return o;
}

TrackingConfig read_tracking(const Node& n) {
  TrackingConfig t;
  t.mode = n.enumeration_or("mode", t.mode, kTrackingModes);
  t.min_iou = n.number_or("min_iou", t.min_iou, 0.0, 1.0);
  t.max_coast_frames = n.integer_or("max_coast_frames", t.max_coast_frames, 1, 1000);
  t.max_points = n.integer_or("max_points", t.max_points, 4, 1000);
  t.min_points = n.integer_or("min_points", t.min_points, 3, 1000);
  if (t.min_points > t.max_points) n.fail("min_points", "is above tracking.max_points");
  t.detector_delay_s = n.number_or("detector_delay_s", t.detector_delay_s, 0.0, 10.0);
  return t;
}

PublishConfig read_publish(const Node& n) {
  PublishConfig p;
  p.kind = n.enumeration_or("kind", p.kind, kPublishKinds);
  if (n.has("dds_settings")) p.dds_settings = existing(n, "dds_settings");
  return p;
}

}  // namespace

std::vector<std::string> read_class_names(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open class-names file");
  std::vector<std::string> names;
  std::string line;
  int number = 0, blank_line = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) {
      if (!blank_line) blank_line = number;
      continue;
    }
    if (blank_line) {
      throw std::runtime_error(path + ":" + std::to_string(blank_line) +
                               ": blank line inside the class list (it would shift every later class index)");
    }
    names.push_back(line);
  }
  if (names.empty()) throw std::runtime_error(path + ": no class names");
  return names;
}

PerceptionConfig parse_perception_config(const std::string& text, const std::string& source_name,
                                         const std::string& base_dir) {
  const Node root = Node::parse(text, source_name, base_dir);
  PerceptionConfig c;
  c.file = source_name;
  c.camera_id = root.integer_or("camera_id", c.camera_id, 0, 1 << 30);
  c.source = read_source(root.child("source"));
  c.detector = read_detector(root.child("detector"));
  c.target = read_target(root.child("target"), c.detector.class_names, c.detector.names);
  if (c.target.min_confidence < c.detector.confidence) {
    root.child("target").fail("min_confidence", "is below detector.confidence (" +
                                                    std::to_string(c.detector.confidence) +
                                                    "): such detections are never produced");
  }
  c.filter_window = root.integer_or("filter_window", c.filter_window, 1, 512);
  if (const auto f = root.optional_child("faults")) c.faults = config::read_detector_faults(*f, true);
  if (root.has("tracking")) c.tracking = read_tracking(root.child("tracking"));
  if (root.has("output")) c.output = read_output(root.child("output"));
  if (root.has("publish")) c.publish = read_publish(root.child("publish"));
  c.stats_period_s = root.number_or("stats_period_s", c.stats_period_s, 0.0, 3600.0);
  root.reject_unknown_keys();
  return c;
}

PerceptionConfig load_perception_config(const std::string& path) {
  const std::optional<std::string> text = fileio::read_file(path);
  if (!text) throw config::ConfigError(path, 0, "", "cannot open file");
  const std::string base = fs::path(path).parent_path().string();
  return parse_perception_config(*text, path, base.empty() ? "." : base);
}

std::string effective_config_yaml(const PerceptionConfig& c) {
  return config_yaml(c, "effective configuration of ildvs-perception, from " + c.file);
}

std::string config_yaml(const PerceptionConfig& c, const std::string& header) {
  YAML::Emitter out;
  config::start_config_text(out);
  const auto key = [&out](const char* k) -> YAML::Emitter& { return out << YAML::Key << k << YAML::Value; };
  out << YAML::BeginMap;
  key("camera_id") << c.camera_id;

  const auto& src = c.source;
  key("source") << YAML::BeginMap;
  key("kind") << config::name_of(src.kind, kSourceKinds);
  switch (src.kind) {
    case SourceConfig::Kind::camera:
      key("device") << src.device;
      key("width") << src.width;
      key("height") << src.height;
      key("fps") << src.fps;
      key("reopen_period_s") << src.reopen_period_s;
      break;
    case SourceConfig::Kind::sim:
      key("scene") << src.sim.scene;
      key("fps") << src.fps;
      key("pose_from") << config::name_of(src.sim.pose_from, kPoseFrom);
      if (src.sim.pose_from == SimSourceConfig::PoseFrom::fixed)
        config::emit_pose(out, "fixed_pose", src.sim.fixed_base_T_ee);
      key("pose_timeout_s") << src.sim.pose_timeout_s;
      break;
    case SourceConfig::Kind::video:
    case SourceConfig::Kind::images:
      key("path") << src.path;
      key("loop") << src.loop;
      key("pace_fps") << src.pace_fps;
      break;
  }
  out << YAML::EndMap;

  const auto& d = c.detector;
  key("detector") << YAML::BeginMap;
  key("kind") << config::name_of(d.kind, kDetectorKinds);
  key("confidence") << d.confidence;
  if (d.kind == DetectorConfig::Kind::color) {
    const auto& k = d.color;
    key("color") << YAML::Flow << YAML::BeginMap;
    using Bound = std::pair<const char*, int>;
    for (const auto& [name, bound] :
         {Bound{"hue_min", k.hue_min}, Bound{"hue_max", k.hue_max}, Bound{"sat_min", k.sat_min},
          Bound{"sat_max", k.sat_max}, Bound{"val_min", k.val_min}, Bound{"val_max", k.val_max}})
      key(name) << bound;
    key("min_area_px") << k.min_area_px;
    key("class_name") << k.class_name;
    out << YAML::EndMap;
  } else {
    key("model") << d.model;
    key("names") << d.names << YAML::Comment(std::to_string(d.class_names.size()) + " classes");
    if (d.kind == DetectorConfig::Kind::yolo) {
      key("layout") << config::name_of(d.layout, vision::yolo_layout_names);
      if (!d.darknet_cfg.empty()) key("darknet_cfg") << d.darknet_cfg;
      key("input_width") << d.input_width;
      key("input_height") << d.input_height;
      key("resize") << config::name_of(d.letterbox, kResize);
    } else if (d.kind == DetectorConfig::Kind::nanodet) {
      key("input_width") << d.input_width;
      key("input_height") << d.input_height;
    }
    key("nms_iou") << d.nms_iou;
    key("threads") << d.threads;
  }
  out << YAML::EndMap;

  const auto& t = c.target;
  key("target") << YAML::BeginMap;
  key("class") << t.class_name << YAML::Comment("id " + std::to_string(t.class_id));
  key("min_confidence") << t.min_confidence;
  key("max_misses") << t.max_misses;
  key("min_iou") << t.min_iou;
  out << YAML::EndMap;
  key("filter_window") << c.filter_window;
  key("faults");
  config::emit_detector_faults(out, c.faults, true);

  const auto& k = c.tracking;
  key("tracking") << YAML::BeginMap;
  key("mode") << config::name_of(k.mode, kTrackingModes);
  key("min_iou") << k.min_iou;
  key("max_coast_frames") << k.max_coast_frames;
  key("max_points") << k.max_points;
  key("min_points") << k.min_points;
  key("detector_delay_s") << k.detector_delay_s;
  out << YAML::EndMap;

  const auto& o = c.output;
  key("output") << YAML::BeginMap;
  key("annotate") << config::name_of(o.annotate, kAnnotate);
  if (o.annotate != OutputConfig::Annotate::none) {
    key("annotate_path") << o.annotate_path;
    key("annotate_every") << o.annotate_every;
  }
  if (o.desired_corners)
    key("desired_corners") << YAML::Flow
                           << std::vector<double>(o.desired_corners->begin(), o.desired_corners->end());
  key("features_log") << o.features_log;
  key("features_log_max_mb") << o.features_log_max_mb;
  out << YAML::EndMap;

  key("publish") << YAML::BeginMap;
  key("kind") << config::name_of(c.publish.kind, kPublishKinds);
  if (!c.publish.dds_settings.empty()) key("dds_settings") << c.publish.dds_settings;
  out << YAML::EndMap;
  key("stats_period_s") << c.stats_period_s;
  out << YAML::EndMap;
  return config::config_text(out, header);
}

}  // namespace ildvs::perception
