#include "perception_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ildvs::perception {
namespace {

namespace fs = std::filesystem;
using config::Node;

std::string resolve(const std::string& base_dir, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute()) return p;
  return (fs::path(base_dir) / p).lexically_normal().string();
}

int integer(const Node& n, std::string_view key, int fallback, int lo, int hi) {
  const int v = n.get_or<int>(key, fallback);
  if (v < lo || v > hi) {
    n.fail(key,
           std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

// A path that must name an existing regular file (models, names) or directory.
std::string existing(const Node& n, std::string_view key, const std::string& base_dir,
                     bool directory = false) {
  const std::string p = resolve(base_dir, n.get<std::string>(key));
  std::error_code ec;
  const bool ok = directory ? fs::is_directory(p, ec) : fs::is_regular_file(p, ec);
  if (!ok)
    n.fail(key, "'" + p + "' " + (directory ? "is not a directory" : "does not exist or is not a file"));
  return p;
}

SimSourceConfig read_sim(const Node& n, const std::string& base) {
  SimSourceConfig c;
  c.scene = existing(n, "scene", base);
  c.world = sim::load_sim_world(c.scene);  // its errors name its own file, line and key
  c.pose_from = n.choice_or("pose_from", "status", {"status", "fixed"}) == "status"
                    ? SimSourceConfig::PoseFrom::status
                    : SimSourceConfig::PoseFrom::fixed;
  if (c.pose_from == SimSourceConfig::PoseFrom::fixed) {
    const Node pose = n.child("fixed_pose");
    const auto p = pose.numbers("position_m", 3);
    const auto q = pose.numbers("quaternion_wxyz", 4);
    const Eigen::Quaterniond quat(q[0], q[1], q[2], q[3]);
    if (std::abs(quat.norm() - 1.0) > 1e-6) pose.fail("quaternion_wxyz", "must have unit norm");
    c.fixed_base_T_ee = {Eigen::Vector3d(p[0], p[1], p[2]), quat.normalized()};
  }
  c.pose_timeout_s = n.number_or("pose_timeout_s", c.pose_timeout_s, 0.005, 60.0);
  return c;
}

SourceConfig read_source(const Node& n, const std::string& base) {
  SourceConfig s;
  const std::string kind = n.choice("kind", {"camera", "video", "images", "sim"});
  s.kind = kind == "camera"   ? SourceConfig::Kind::camera
           : kind == "video"  ? SourceConfig::Kind::video
           : kind == "images" ? SourceConfig::Kind::images
                              : SourceConfig::Kind::sim;
  if (s.kind == SourceConfig::Kind::sim) {
    s.fps = n.number_or("fps", s.fps, 1.0, 1000.0);
    s.sim = read_sim(n, base);
    s.width = s.sim.world.camera.intrinsics.width;
    s.height = s.sim.world.camera.intrinsics.height;
  } else if (s.kind == SourceConfig::Kind::camera) {
    // The device is checked when opened, not here: a camera may be plugged in after start-up.
    s.device = n.get_or<std::string>("device", s.device);
    s.width = integer(n, "width", s.width, 16, 8192);
    s.height = integer(n, "height", s.height, 16, 8192);
    s.fps = n.number_or("fps", s.fps, 1.0, 1000.0);
    s.reopen_period_s = n.number_or("reopen_period_s", s.reopen_period_s, 0.05, 60.0);
  } else {
    s.path = existing(n, "path", base, s.kind == SourceConfig::Kind::images);
    s.loop = n.get_or<bool>("loop", s.loop);
    s.pace_fps = n.number_or("pace_fps", s.pace_fps, 0.0, 1000.0);
  }
  return s;
}

ColorConfig read_color(const Node& n) {
  ColorConfig c;
  c.hue_min = integer(n, "hue_min", c.hue_min, 0, 179);
  c.hue_max = integer(n, "hue_max", c.hue_max, 0, 179);
  c.sat_min = integer(n, "sat_min", c.sat_min, 0, 255);
  c.sat_max = integer(n, "sat_max", c.sat_max, 0, 255);
  c.val_min = integer(n, "val_min", c.val_min, 0, 255);
  c.val_max = integer(n, "val_max", c.val_max, 0, 255);
  if (c.sat_min > c.sat_max) n.fail("sat_min", "must not exceed sat_max");
  if (c.val_min > c.val_max) n.fail("val_min", "must not exceed val_max");
  c.min_area_px = n.number_or("min_area_px", c.min_area_px, 1.0, 1e8);
  c.class_name = n.get_or<std::string>("class_name", c.class_name);
  if (c.class_name.empty()) n.fail("class_name", "must not be empty");
  return c;
}

DetectorConfig read_detector(const Node& n, const std::string& base) {
  DetectorConfig d;
  const std::string kind = n.choice("kind", {"centernet", "nanodet", "yolo", "color"});
  d.kind = kind == "centernet" ? DetectorConfig::Kind::centernet
           : kind == "nanodet" ? DetectorConfig::Kind::nanodet
           : kind == "yolo"    ? DetectorConfig::Kind::yolo
                               : DetectorConfig::Kind::color;
  d.confidence = n.number_or("confidence", d.confidence, 0.0, 1.0);
  if (d.kind == DetectorConfig::Kind::color) {
    d.color = n.has("color") ? read_color(n.child("color")) : ColorConfig{};
    d.class_names = {d.color.class_name};
    return d;
  }
  d.model = existing(n, "model", base);
  d.names = existing(n, "names", base);
  try {
    d.class_names = read_class_names(d.names);
  } catch (const std::runtime_error& e) {
    n.fail("names", e.what());
  }
  d.nms_iou = n.number_or("nms_iou", d.nms_iou, 0.0, 1.0);
  d.threads = integer(n, "threads", d.threads, 1, 64);
  if (d.kind == DetectorConfig::Kind::yolo) {
    const std::string layout = n.choice("layout", {"darknet", "yolov5", "yolov8"});
    vision::parse_yolo_layout(layout, d.layout);
    const bool onnx = d.model.size() >= 5 && d.model.compare(d.model.size() - 5, 5, ".onnx") == 0;
    if (d.layout == vision::YoloLayout::darknet) {
      if (onnx) n.fail("model", "layout darknet needs Darknet .weights, not an ONNX file");
      d.darknet_cfg = existing(n, "darknet_cfg", base);
    } else if (!onnx) {
      n.fail("model", "layout " + layout + " needs an ONNX export (.onnx)");
    }
    const int default_size = d.layout == vision::YoloLayout::darknet ? 416 : 640;
    d.input_width = integer(n, "input_width", default_size, 32, 4096);
    d.input_height = integer(n, "input_height", default_size, 32, 4096);
    if (d.input_width % 32 || d.input_height % 32)
      n.fail("input_width", "YOLO input sizes must be multiples of 32");
    d.letterbox = n.choice_or("resize", d.layout == vision::YoloLayout::darknet ? "stretch" : "letterbox",
                              {"letterbox", "stretch"}) == "letterbox";
  } else if (d.kind == DetectorConfig::Kind::nanodet) {
    // The converted graph has the fixed input it was converted for (tools/fetch-models: 416 and 320); the
    // detector checks the heads against it when it loads.
    d.input_width = integer(n, "input_width", 416, 32, 4096);
    d.input_height = integer(n, "input_height", d.input_width, 32, 4096);
    if (d.input_width % 32 || d.input_height % 32)
      n.fail("input_width", "NanoDet input sizes must be multiples of 32 (its coarsest stride)");
    if (d.class_names.size() != 80) {
      n.fail("names", "the NanoDet model has 80 COCO classes, '" + d.names + "' lists " +
                          std::to_string(d.class_names.size()));
    }
  } else {
    // The converted CenterNet graph has a fixed 512 x 512 input (see tools/centernet).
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
  t.max_misses = integer(n, "max_misses", t.max_misses, 1, 10000);
  t.min_iou = n.number_or("min_iou", t.min_iou, 0.0, 1.0);
  return t;
}

OutputConfig read_output(const Node& n, const std::string& base) {
  OutputConfig o;
  const std::string a = n.choice_or("annotate", "none", {"none", "images", "video"});
  o.annotate = a == "none"     ? OutputConfig::Annotate::none
               : a == "images" ? OutputConfig::Annotate::images
                               : OutputConfig::Annotate::video;
  if (o.annotate != OutputConfig::Annotate::none) {
    o.annotate_path = resolve(base, n.get<std::string>("annotate_path"));
    o.annotate_every = integer(n, "annotate_every", o.annotate_every, 1, 1000000);
  }
  if (n.has("desired_corners")) {
    const auto v = n.numbers("desired_corners", 8);
    std::array<double, 8> g{};
    std::copy(v.begin(), v.end(), g.begin());
    o.desired_corners = g;
  }
  o.features_log = resolve(base, n.get_or<std::string>("features_log", ""));
  return o;
}

TrackingConfig read_tracking(const Node& n) {
  TrackingConfig t;
  t.mode = n.choice_or("mode", "sync", {"sync", "flow"}) == "flow" ? TrackingConfig::Mode::flow
                                                                   : TrackingConfig::Mode::sync;
  t.min_iou = n.number_or("min_iou", t.min_iou, 0.0, 1.0);
  t.max_coast_frames = integer(n, "max_coast_frames", t.max_coast_frames, 1, 1000);
  t.max_points = integer(n, "max_points", t.max_points, 4, 1000);
  t.min_points = integer(n, "min_points", t.min_points, 3, 1000);
  if (t.min_points > t.max_points) n.fail("min_points", "is above tracking.max_points");
  t.detector_delay_s = n.number_or("detector_delay_s", t.detector_delay_s, 0.0, 10.0);
  return t;
}

PublishConfig read_publish(const Node& n, const std::string& base) {
  PublishConfig p;
  p.kind = n.choice_or("kind", "dds", {"dds", "none"}) == "dds" ? PublishConfig::Kind::dds
                                                                : PublishConfig::Kind::none;
  if (n.has("dds_settings")) p.dds_settings = existing(n, "dds_settings", base);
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
  const Node root = Node::parse(text, source_name);
  PerceptionConfig c;
  c.file = source_name;
  c.camera_id = integer(root, "camera_id", c.camera_id, 0, 1 << 30);
  c.source = read_source(root.child("source"), base_dir);
  c.detector = read_detector(root.child("detector"), base_dir);
  c.target = read_target(root.child("target"), c.detector.class_names, c.detector.names);
  if (c.target.min_confidence < c.detector.confidence) {
    root.child("target").fail("min_confidence", "is below detector.confidence (" +
                                                    std::to_string(c.detector.confidence) +
                                                    "): such detections are never produced");
  }
  c.filter_window = integer(root, "filter_window", c.filter_window, 1, 512);
  if (const auto f = root.optional_child("faults")) {
    c.faults.corner_jitter_px = f->number_or("corner_jitter_px", 0.0, 0.0, 100.0);
    c.faults.aspect_jitter = f->number_or("aspect_jitter", 0.0, 0.0, 0.49);
    c.faults.dropout_probability = f->number_or("dropout_probability", 0.0, 0.0, 1.0);
    c.faults.false_positive_probability = f->number_or("false_positive_probability", 0.0, 0.0, 1.0);
    c.faults.seed = static_cast<std::uint64_t>(integer(*f, "seed", 1, 0, 2147483647));
  }
  if (root.has("tracking")) c.tracking = read_tracking(root.child("tracking"));
  if (root.has("output")) c.output = read_output(root.child("output"), base_dir);
  if (root.has("publish")) c.publish = read_publish(root.child("publish"), base_dir);
  c.stats_period_s = root.number_or("stats_period_s", c.stats_period_s, 0.0, 3600.0);
  root.reject_unknown_keys();
  return c;
}

PerceptionConfig load_perception_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw config::ConfigError(path, 0, "", "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  const std::string base = fs::path(path).parent_path().string();
  return parse_perception_config(text.str(), path, base.empty() ? "." : base);
}

std::string describe(const PerceptionConfig& c) {
  std::ostringstream s;
  const auto& src = c.source;
  s << "camera_id: " << c.camera_id << "\nsource:\n";
  switch (src.kind) {
    case SourceConfig::Kind::camera:
      s << "  kind: camera\n  device: " << src.device << "\n  width: " << src.width
        << "\n  height: " << src.height << "\n  fps: " << src.fps
        << "\n  reopen_period_s: " << src.reopen_period_s << "\n";
      break;
    case SourceConfig::Kind::sim: {
      const auto& k = src.sim;
      s << "  kind: sim\n  scene: " << k.scene << "\n  fps: " << src.fps
        << "\n  pose_from: " << (k.pose_from == SimSourceConfig::PoseFrom::status ? "status" : "fixed")
        << "\n";
      if (k.pose_from == SimSourceConfig::PoseFrom::fixed) {
        const auto& p = k.fixed_base_T_ee.position;
        const auto& q = k.fixed_base_T_ee.orientation;
        s << "  fixed_pose: {position_m: [" << p.x() << ", " << p.y() << ", " << p.z()
          << "], quaternion_wxyz: [" << q.w() << ", " << q.x() << ", " << q.y() << ", " << q.z() << "]}\n";
      }
      s << "  pose_timeout_s: " << k.pose_timeout_s << "\n";
      break;
    }
    case SourceConfig::Kind::video:
    case SourceConfig::Kind::images:
      s << "  kind: " << (src.kind == SourceConfig::Kind::video ? "video" : "images")
        << "\n  path: " << src.path << "\n  loop: " << (src.loop ? "true" : "false")
        << "\n  pace_fps: " << src.pace_fps << "\n";
      break;
  }
  const auto& d = c.detector;
  s << "detector:\n  kind: "
    << (d.kind == DetectorConfig::Kind::centernet ? "centernet"
        : d.kind == DetectorConfig::Kind::nanodet ? "nanodet"
        : d.kind == DetectorConfig::Kind::yolo    ? "yolo"
                                                  : "color")
    << "\n  confidence: " << d.confidence << "\n";
  if (d.kind == DetectorConfig::Kind::color) {
    const auto& k = d.color;
    s << "  color: {hue_min: " << k.hue_min << ", hue_max: " << k.hue_max << ", sat_min: " << k.sat_min
      << ", sat_max: " << k.sat_max << ", val_min: " << k.val_min << ", val_max: " << k.val_max
      << ", min_area_px: " << k.min_area_px << ", class_name: " << k.class_name << "}\n";
  } else {
    s << "  model: " << d.model << "\n  names: " << d.names << " (" << d.class_names.size() << " classes)\n";
    if (d.kind == DetectorConfig::Kind::yolo) {
      s << "  layout: " << vision::to_string(d.layout) << "\n";
      if (!d.darknet_cfg.empty()) s << "  darknet_cfg: " << d.darknet_cfg << "\n";
      s << "  resize: " << (d.letterbox ? "letterbox" : "stretch") << "\n";
    }
    s << "  input: " << d.input_width << "x" << d.input_height << "\n  nms_iou: " << d.nms_iou
      << "\n  threads: " << d.threads << "\n";
  }
  s << "target:\n  class: " << c.target.class_name << " (id " << c.target.class_id
    << ")\n  min_confidence: " << c.target.min_confidence << "\n  max_misses: " << c.target.max_misses
    << "\n  min_iou: " << c.target.min_iou << "\nfilter_window: " << c.filter_window;
  if (c.faults.any()) {
    s << "\nfaults: {corner_jitter_px: " << c.faults.corner_jitter_px
      << ", aspect_jitter: " << c.faults.aspect_jitter
      << ", dropout_probability: " << c.faults.dropout_probability
      << ", false_positive_probability: " << c.faults.false_positive_probability
      << ", seed: " << c.faults.seed << "}";
  }
  const auto& t = c.tracking;
  s << "\ntracking:\n  mode: " << (t.mode == TrackingConfig::Mode::flow ? "flow" : "sync");
  if (t.mode == TrackingConfig::Mode::flow) {
    s << "\n  min_iou: " << t.min_iou << "\n  max_coast_frames: " << t.max_coast_frames
      << "\n  max_points: " << t.max_points << "\n  min_points: " << t.min_points;
  }
  if (t.detector_delay_s > 0) s << "\n  detector_delay_s: " << t.detector_delay_s;
  s << "\noutput:\n  annotate: "
    << (c.output.annotate == OutputConfig::Annotate::none     ? "none"
        : c.output.annotate == OutputConfig::Annotate::images ? "images"
                                                              : "video");
  if (c.output.annotate != OutputConfig::Annotate::none) s << " -> " << c.output.annotate_path;
  s << "\n  desired_corners: " << (c.output.desired_corners ? "set" : "none")
    << "\n  features_log: " << (c.output.features_log.empty() ? "none" : c.output.features_log)
    << "\npublish:\n  kind: " << (c.publish.kind == PublishConfig::Kind::dds ? "dds" : "none")
    << "\n  dds_settings: " << (c.publish.dds_settings.empty() ? "(default)" : c.publish.dds_settings)
    << "\nstats_period_s: " << c.stats_period_s << "\n";
  return s.str();
}

}  // namespace ildvs::perception
