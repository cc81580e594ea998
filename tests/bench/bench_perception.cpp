// Frames per second and per-stage latency of the perception loop at 640 x 480 for each detector backend, in
// process: frames from memory (opencv-doc's vtest.avi resized to 640 x 480, or a synthetic scene), the real
// PerceptionLoop, the real detectors, a sink that only counts (or the real DDS publisher with --dds).
//
// YOLO runs the standard yolov2-tiny / yolov3-tiny / yolov4-tiny architectures (COCO heads) with random
// weights the bench writes itself: no trained weights can be obtained here, and the cost of a forward pass
// does not depend on the weights' values. CenterNet runs the real converted model (tools/fetch-models).
//
// Backends run interleaved, --repeat times; each row is the repetition with the median total latency. Ratios
// are to yolov2-tiny (the paper's detector) measured in the same run, which a shared host's load moves less
// than absolute figures.
//
// --modes sync,flow adds rows for the decoupled loop (tracking mode flow): frames are delivered at the
// camera's 30 fps (--camera-fps), detection runs in its own thread, and the rows report published features
// per second, detections per second, capture-to-publish latency and the tracked boxes' drift against the next
// detection of the same frame (median centre distance, px).
//
// usage: bench_perception [--frames N (default 60)] [--repeat R (default 3)] [--backends color,...] [--dds]
//                         [--modes sync,flow] [--camera-fps F]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../perception/darknet_files.hpp"
#include "../perception/test_files.hpp"
#include "cli/args.hpp"
#include "detector.hpp"
#include "pacer.hpp"
#include "perception_loop.hpp"
#include "publisher.hpp"

namespace ildvs::perception {
namespace {

namespace fs = std::filesystem;

// Frames from memory, delivered at `fps` like a camera (0: as fast as the loop takes them).
class MemorySource final : public FrameSource {
 public:
  MemorySource(const std::vector<cv::Mat>& frames, double fps) : frames_(frames), pacer_(fps) {}
  ReadResult read(Frame& f) override {
    pacer_.wait();
    f.image = frames_[next_++ % frames_.size()];
    f.index = next_;
    f.stamp_ns = clock::realtime_ns();
    f.capture_mono_ns = clock::monotonic_ns();
    return {ReadStatus::frame, {}};
  }
  std::string describe() const override { return "memory"; }

 private:
  const std::vector<cv::Mat>& frames_;
  Pacer pacer_;
  std::size_t next_ = 0;
};

class CountingSink final : public FeatureSink {
 public:
  void publish(const FrameReport& r) override { valid += r.features.valid ? 1 : 0; }
  std::string describe() const override { return "counter"; }
  std::uint64_t valid = 0;
};

std::vector<cv::Mat> load_frames(int count) {
  std::vector<cv::Mat> frames;
  cv::VideoCapture cap((sample_data_dir() / "vtest.avi").string());
  cv::Mat f;
  while (cap.isOpened() && static_cast<int>(frames.size()) < count && cap.read(f)) {
    cv::Mat r;
    cv::resize(f, r, {640, 480});
    frames.push_back(r);
  }
  if (frames.empty()) {
    std::fprintf(stderr, "bench_perception: vtest.avi not found (opencv-doc); using a synthetic scene\n");
    for (int k = 0; k < count; ++k) {
      cv::Mat img(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
      frames.push_back(img);
    }
  }
  // The colour backend's target: a red 120 x 90 marker with dark dots (corners for the flow tracker) on a
  // periodic path over the scene, so the frames loop without a jump.
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const double phase = 2.0 * CV_PI * static_cast<double>(k) / static_cast<double>(frames.size());
    const int x = static_cast<int>(std::lround(260 + 120 * std::sin(phase)));
    const int y = static_cast<int>(std::lround(200 + 40 * std::cos(phase)));
    cv::rectangle(frames[k], cv::Rect(x, y, 120, 90), cv::Scalar(0, 0, 230), cv::FILLED);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 5; ++c)
        cv::rectangle(frames[k], cv::Rect(x + 10 + 22 * c, y + 10 + 20 * r, 8, 8), cv::Scalar(0, 0, 0),
                      cv::FILLED);
  }
  return frames;
}

// The Darknet tiny architectures (the paper's yolov2-tiny, and v3/v4-tiny) with 80 COCO classes.
struct TinyYolo {
  std::string cfg;
  std::vector<DarknetConv> convs;
};

TinyYolo yolov2_tiny() {
  std::ostringstream cfg;
  cfg << "[net]\nwidth=416\nheight=416\nchannels=3\n\n";
  std::vector<DarknetConv> convs;
  int c = 3;
  const int widths[] = {16, 32, 64, 128, 256, 512};
  for (int i = 0; i < 6; ++i) {
    cfg << "[convolutional]\nbatch_normalize=1\nfilters=" << widths[i]
        << "\nsize=3\nstride=1\npad=1\nactivation=leaky\n\n[maxpool]\nsize=2\nstride=" << (i < 5 ? 2 : 1)
        << "\n\n";
    convs.push_back({widths[i], c, 3, true, {}});
    c = widths[i];
  }
  for (int f : {1024, 512}) {
    cfg << "[convolutional]\nbatch_normalize=1\nfilters=" << f
        << "\nsize=3\nstride=1\npad=1\nactivation=leaky\n\n";
    convs.push_back({f, c, 3, true, {}});
    c = f;
  }
  cfg << "[convolutional]\nsize=1\nstride=1\npad=1\nfilters=425\nactivation=linear\n\n"
      << "[region]\nanchors=0.57273,0.677385,1.87446,2.06253,3.33843,5.47434,7.88282,3.52778,9.77052,9."
         "16828\n"
      << "bias_match=1\nclasses=80\ncoords=4\nnum=5\nsoftmax=1\nthresh=0.6\n";
  convs.push_back({425, c, 1, false, {}});
  return {cfg.str(), convs};
}

// yolov3-tiny: two YOLO heads (13 x 13 and 26 x 26), an upsample and a route.
TinyYolo yolov3_tiny() {
  std::ostringstream cfg;
  cfg << "[net]\nwidth=416\nheight=416\nchannels=3\n\n";
  std::vector<DarknetConv> convs;
  const auto conv = [&](int filters, int channels, int size, bool bn, const char* act) {
    cfg << "[convolutional]\n"
        << (bn ? "batch_normalize=1\n" : "") << "filters=" << filters << "\nsize=" << size
        << "\nstride=1\npad=1\nactivation=" << act << "\n\n";
    convs.push_back({filters, channels, size, bn, {}});
  };
  int c = 3;
  const int widths[] = {16, 32, 64, 128, 256, 512};
  for (int i = 0; i < 6; ++i) {
    conv(widths[i], c, 3, true, "leaky");  // layers 0, 2, 4, 6, 8 (route source), 10
    cfg << "[maxpool]\nsize=2\nstride=" << (i < 5 ? 2 : 1) << "\n\n";
    c = widths[i];
  }
  conv(1024, 512, 3, true, "leaky");   // 12
  conv(256, 1024, 1, true, "leaky");   // 13
  conv(512, 256, 3, true, "leaky");    // 14
  conv(255, 512, 1, false, "linear");  // 15
  const char* anchors = "anchors=10,14,23,27,37,58,81,82,135,169,344,319\nclasses=80\nnum=6\n";
  cfg << "[yolo]\nmask=3,4,5\n" << anchors << "\n";  // 16
  cfg << "[route]\nlayers=-4\n\n";                   // 17 -> 13 (256)
  conv(128, 256, 1, true, "leaky");                  // 18
  cfg << "[upsample]\nstride=2\n\n";                 // 19
  cfg << "[route]\nlayers=-1,8\n\n";                 // 20: 128 + 256
  conv(256, 384, 3, true, "leaky");                  // 21
  conv(255, 256, 1, false, "linear");                // 22
  cfg << "[yolo]\nmask=0,1,2\n" << anchors;          // 23
  return {cfg.str(), convs};
}

struct Result {
  std::string backend;
  double fps = 0;
  vision::StageSummary capture, inference, post, publish, total;
  std::uint64_t valid = 0;
  LoopCounters counters;
  double seconds = 0;
};

Result measure(const std::string& name, const PerceptionConfig& config, const std::vector<cv::Mat>& frames,
               int count, FeatureSink* publisher, double camera_fps) {
  auto detector = make_detector(config.detector);
  MemorySource source(frames, 0.0);
  CountingSink counter;
  FeatureSink& sink = publisher ? *publisher : counter;
  PerceptionLoop loop(config, source, *detector, sink, nullptr);
  for (int i = 0; i < 3; ++i)
    loop.step();  // warm-up: first inferences allocate
  const bool flow = config.tracking.mode == TrackingConfig::Mode::flow;
  MemorySource camera(frames, flow ? camera_fps : 0.0);
  const std::unique_ptr<FrameLoop> timed = make_frame_loop(config, camera, *detector, sink, nullptr);
  const std::int64_t t0 = clock::monotonic_ns();
  for (int i = 0; i < count; ++i)
    timed->step();
  const double seconds = static_cast<double>(clock::monotonic_ns() - t0) * 1e-9;
  const auto& l = timed->latency();
  return {name + (flow ? " +flow" : ""),
          count / seconds,
          l.summary(vision::Stage::capture),
          l.summary(vision::Stage::inference),
          l.summary(vision::Stage::post),
          l.summary(vision::Stage::publish),
          l.summary(vision::Stage::total),
          timed->counters().valid,
          timed->counters(),
          seconds};
}

}  // namespace
}  // namespace ildvs::perception

int main(int argc, char** argv) {
  using namespace ildvs::perception;
  int frames = 60;
  int repeat = 3;
  std::string backends = "color,yolov2-tiny,yolov3-tiny,centernet";
  bool dds = false;
  std::string modes = "sync";
  double camera_fps = 30.0;
  double detector_delay_s = 0.0;
  ildvs::cli::ArgParser args("bench_perception",
                             "FPS and per-stage latency of each detector backend at 640x480.");
  args.option("--frames", frames, "timed frames per backend")
      .option("--repeat", repeat, "interleaved repetitions; the median one is reported")
      .option("--backends", backends,
              "comma-separated: color, yolov2-tiny, yolov3-tiny, centernet, nanodet-416, nanodet-320")
      .flag("--dds", dds, "publish through the real DDS publisher instead of a counting sink")
      .option("--modes", modes, "comma-separated tracking modes: sync (detector rate), flow (camera rate)")
      .option("--camera-fps", camera_fps, "flow mode: the rate frames are delivered at")
      .option("--detector-delay", detector_delay_s,
              "seconds added to every detection (a slower detector, e.g. 0.15 for CenterNet's cost)");
  if (auto code = args.parse(argc, argv)) return *code;
  if (frames < 1 || repeat < 1 || !(camera_fps > 0) || !(detector_delay_s >= 0) ||
      (modes != "sync" && modes != "flow" && modes != "sync,flow" && modes != "flow,sync")) {
    std::fprintf(
        stderr,
        "bench_perception: --frames and --repeat must be >= 1, --camera-fps > 0, --modes sync and/or flow\n");
    return 2;
  }

  const auto images = load_frames(std::min(frames, 60));
  TempDir dir;
  std::unique_ptr<FeatureSink> publisher;
  if (dds) publisher = make_publisher(PublishConfig{});

  std::vector<std::pair<std::string, PerceptionConfig>> configs;
  std::stringstream list(backends);
  for (std::string b; std::getline(list, b, ',');) {
    PerceptionConfig c;
    c.source.kind = SourceConfig::Kind::video;
    c.filter_window = 50;
    c.stats_period_s = 0;
    c.tracking.detector_delay_s = detector_delay_s;
    c.detector.threads = 2;
    c.detector.confidence = 0.3;
    c.target.min_confidence = 0.4;
    if (b == "color") {
      c.detector.kind = DetectorConfig::Kind::color;
      c.detector.class_names = {"marker"};
      c.target.class_id = 0;
    } else if (b == "yolov2-tiny" || b == "yolov3-tiny") {
      const TinyYolo net = b == "yolov2-tiny" ? yolov2_tiny() : yolov3_tiny();
      std::ofstream(dir.path() / (b + ".cfg")) << net.cfg;
      write_darknet_weights(dir.path() / (b + ".weights"), net.convs, 0.01f);
      c.detector.kind = DetectorConfig::Kind::yolo;
      c.detector.layout = ildvs::vision::YoloLayout::darknet;
      c.detector.darknet_cfg = (dir.path() / (b + ".cfg")).string();
      c.detector.model = (dir.path() / (b + ".weights")).string();
      c.detector.class_names = read_class_names((repo_config_dir() / "coco.names").string());
      c.detector.input_width = c.detector.input_height = 416;
      c.detector.confidence = 0.6;  // random weights: keep the candidate count (and NMS cost) realistic
      c.target.min_confidence = 0.6;
      c.target.class_id = 41;
    } else if (b == "centernet") {
      if (!fs::exists(centernet_model())) {
        std::fprintf(stderr, "bench_perception: %s missing (tools/fetch-models): skipping centernet\n",
                     centernet_model().c_str());
        continue;
      }
      c.detector.kind = DetectorConfig::Kind::centernet;
      c.detector.model = centernet_model().string();
      c.detector.class_names = read_class_names((repo_config_dir() / "coco.names").string());
      c.detector.input_width = c.detector.input_height = 512;
      c.target.class_id = 0;  // vtest.avi shows pedestrians
    } else if (b == "nanodet-416" || b == "nanodet-320") {
      const int size = b == "nanodet-416" ? 416 : 320;
      if (!fs::exists(nanodet_model(size))) {
        std::fprintf(stderr, "bench_perception: %s missing (tools/fetch-models): skipping %s\n",
                     nanodet_model(size).c_str(), b.c_str());
        continue;
      }
      c.detector.kind = DetectorConfig::Kind::nanodet;
      c.detector.model = nanodet_model(size).string();
      c.detector.class_names = read_class_names((repo_config_dir() / "coco.names").string());
      c.detector.input_width = c.detector.input_height = size;
      c.target.class_id = 0;  // vtest.avi shows pedestrians
    } else {
      std::fprintf(stderr, "bench_perception: unknown backend '%s'\n", b.c_str());
      return 2;
    }
    if (modes.find("sync") != std::string::npos) configs.emplace_back(b, c);
    if (modes.find("flow") != std::string::npos) {
      c.tracking.mode = TrackingConfig::Mode::flow;
      configs.emplace_back(b, c);
    }
  }
  std::vector<std::vector<Result>> runs(configs.size());
  for (int r = 0; r < repeat; ++r) {
    for (std::size_t i = 0; i < configs.size(); ++i) {
      std::fprintf(stderr, "bench_perception: %s, %d frames (run %d/%d)...\n", configs[i].first.c_str(),
                   frames, r + 1, repeat);
      runs[i].push_back(
          measure(configs[i].first, configs[i].second, images, frames, publisher.get(), camera_fps));
    }
  }
  std::vector<Result> results;
  for (auto& v : runs) {
    std::sort(v.begin(), v.end(),
              [](const Result& a, const Result& b) { return a.total.median_ms < b.total.median_ms; });
    results.push_back(v[v.size() / 2]);
  }
  double baseline = 0;
  for (const Result& r : results) {
    if (r.backend == "yolov2-tiny") baseline = r.total.median_ms;
  }

  std::printf(
      "| backend | fps | capture | inference | post | publish | total (p99) | x yolov2-tiny | x 30 fps "
      "budget "
      "| valid |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Result& r : results) {
    char ratio[16] = "-";
    if (baseline > 0) std::snprintf(ratio, sizeof ratio, "%.2f", r.total.median_ms / baseline);
    std::printf("| %s | %.1f | %.2f | %.1f | %.2f | %.3f | %.1f (%.1f) | %s | %.2f | %llu/%d |\n",
                r.backend.c_str(), r.fps, r.capture.median_ms, r.inference.median_ms, r.post.median_ms,
                r.publish.median_ms, r.total.median_ms, r.total.p99_ms, ratio,
                r.total.median_ms / (1000.0 / 30.0), static_cast<unsigned long long>(r.valid), frames);
  }
  std::printf(
      "(stage latencies: median ms over the timed frames of the median run; 'x 30 fps budget' = median "
      "total / 33.3 ms; +flow rows: total = capture to publish, inference = per detection)\n\n");
  std::printf(
      "| backend | published/s | detections/s | valid | tracked | capture-to-publish median (p99) ms | drift "
      "median px (n) | dropped |\n|---|---|---|---|---|---|---|---|\n");
  for (const Result& r : results) {
    const LoopCounters& c = r.counters;
    std::printf("| %s | %.1f | %.1f | %llu | %llu | %.1f (%.1f) | %.3f (%llu) | %llu |\n", r.backend.c_str(),
                static_cast<double>(c.published) / r.seconds, static_cast<double>(c.detections) / r.seconds,
                static_cast<unsigned long long>(c.valid), static_cast<unsigned long long>(c.tracked),
                r.total.median_ms, r.total.p99_ms, c.drift_median_px,
                static_cast<unsigned long long>(c.drift_samples),
                static_cast<unsigned long long>(c.handoff_drops));
  }
  return 0;
}
