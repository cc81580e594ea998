// The ildvs-perception binary as an operator runs it: real YAML files, real image/video files written by the
// test, the features log read back. Bad input must give a clear error (exit 2) or explicit invalid samples
// while the process stays up.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "perception_config.hpp"
#include "test_files.hpp"

namespace ildvs::perception {
namespace {

namespace fs = std::filesystem;

struct ProcessRun {
  int exit_code = -1;
  std::string err;
  std::vector<std::string> samples;  // lines of the features log
  std::vector<nlohmann::json> json;  // the same, parsed (a line that is not JSON parses to null)
};

// The features log writes exact doubles; the values these tests compare were printed with 3 decimals.
constexpr double kLogTolerance = 5e-4;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

ProcessRun run(const fs::path& dir, const std::string& yaml, const std::string& extra_args = "") {
  std::ofstream(dir / "p.yaml") << yaml;
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = std::string(ILDVS_PERCEPTION_BIN) + " --config " + (dir / "p.yaml").string() + " " +
                          extra_args + " >/dev/null 2>" + err.string();
  const int status = std::system(cmd.c_str());
  ProcessRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err);
  std::ifstream log(dir / "features.jsonl");
  for (std::string line; std::getline(log, line);) {
    r.samples.push_back(line);
    r.json.push_back(nlohmann::json::parse(line, nullptr, false, false));
    if (r.json.back().is_discarded()) r.json.back() = nullptr;
  }
  return r;
}

// The detector section for a CenterNet model at `model` with the shipped class names: "detector:" on the
// section's first line, "model:" on its third.
std::string centernet_detector(const std::string& model) {
  return "detector:\n"
         "  kind: centernet\n"
         "  model: " +
         model + "\n  names: " + (repo_config_dir() / "coco.names").string() + "\n";
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// A grey 320 x 240 frame with a red rectangle (the colour detector's target) at (x, y), 60 x 40.
cv::Mat frame_with_marker(int x, int y) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::rectangle(img, cv::Rect(x, y, 60, 40), cv::Scalar(0, 0, 230), cv::FILLED);
  return img;
}

const char* kColorDetector =
    "detector: {kind: color, confidence: 0.5, color: {hue_min: 170, hue_max: 10, sat_min: 120, val_min: 70, "
    "class_name: marker}}\n"
    "target: {class: marker, min_confidence: 0.5, max_misses: 2}\n"
    "publish: {kind: none}\n";

TEST(PerceptionProcess, HelpExitsZeroAndBadArgumentsExitTwo) {
  TempDir dir;
  EXPECT_EQ(WEXITSTATUS(std::system((std::string(ILDVS_PERCEPTION_BIN) + " --help >/dev/null").c_str())), 0);
  EXPECT_EQ(
      WEXITSTATUS(std::system((std::string(ILDVS_PERCEPTION_BIN) + " --frobnicate 2>/dev/null").c_str())), 2);
  EXPECT_EQ(WEXITSTATUS(std::system((std::string(ILDVS_PERCEPTION_BIN) + " 2>/dev/null").c_str())), 2);
}

// stdout of `ildvs-perception ARGS` (stderr to err.txt in `dir`), with its exit code.
std::pair<int, std::string> run_stdout(const fs::path& dir, const std::string& args) {
  const fs::path out = dir / "stdout.txt";
  const int status = std::system((std::string(ILDVS_PERCEPTION_BIN) + " " + args + " >" + out.string() +
                                  " 2>" + (dir / "err.txt").string())
                                     .c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out)};
}

TEST(PerceptionProcess, CheckAndPrintConfigAreTheOneCliOfBothProcesses) {
  TempDir dir;
  fs::create_directories(dir.path() / "frames");
  cv::imwrite((dir.path() / "frames" / "00.png").string(),
              frame_with_marker(100, 100));  // --check opens the source
  std::ofstream(dir.path() / "p.yaml") << "source: {kind: images, path: frames}\n"
                                       << kColorDetector << "tracking: {mode: flow, max_points: 32}\n";
  const std::string config = (dir.path() / "p.yaml").string();
  const auto [check_code, check_out] = run_stdout(dir.path(), "--config " + config + " --check");
  EXPECT_EQ(check_code, 0) << slurp(dir.path() / "err.txt");
  EXPECT_EQ(check_out, "");
  // The effective config is logged on stderr as the same YAML.
  EXPECT_TRUE(has(slurp(dir.path() / "err.txt"), "tracking:\n  mode: flow\n"))
      << slurp(dir.path() / "err.txt");
  const auto [print_code, printed] = run_stdout(dir.path(), "--config " + config + " --print-config");
  ASSERT_EQ(print_code, 0) << slurp(dir.path() / "err.txt");
  EXPECT_TRUE(has(printed, "  path: " + (dir.path() / "frames").string() + "\n")) << printed;
  EXPECT_TRUE(has(printed, "  max_points: 32\n")) << printed;
  // What it prints reads back to the same configuration, printed the same.
  std::ofstream(dir.path() / "printed.yaml") << printed;
  const auto [again_code, again] = run_stdout(
      dir.path(), "--config " + (dir.path() / "printed.yaml").string() + " --check --print-config");
  ASSERT_EQ(again_code, 0) << slurp(dir.path() / "err.txt");
  EXPECT_EQ(again.substr(again.find('\n')), printed.substr(printed.find('\n')));
  std::ofstream(dir.path() / "p.yaml") << "source: {kind: images, path: frames}\n"
                                       << kColorDetector << "filter_window: 0\n";
  const auto [bad_code, bad_out] = run_stdout(dir.path(), "--config " + config + " --check");
  EXPECT_EQ(bad_code, 2);
  EXPECT_TRUE(has(slurp(dir.path() / "err.txt"), "filter_window: 0 is out of range [1, 512]"))
      << slurp(dir.path() / "err.txt");
  const auto [help_code, help] = run_stdout(dir.path(), "--help");
  EXPECT_EQ(help_code, 0);
  EXPECT_TRUE(has(help, "--check ") && has(help, "--print-config") && has(help, "the same on ildvs-controld"))
      << help;
}

TEST(PerceptionProcess, MissingModelFileIsAStartupErrorNamingKeyAndPath) {
  TempDir dir;
  fs::create_directories(dir.path() / "frames");
  const ProcessRun r =
      run(dir.path(), "source: {kind: images, path: frames}\n" + centernet_detector("models/centernet.pb") +
                          "target: {class: cup}\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "p.yaml:4: detector.model: '" + (dir.path() / "models/centernet.pb").string() +
                             "' does not exist or is not a file"))
      << r.err;
}

TEST(PerceptionProcess, AModelFileThatIsNotAModelIsAStartupError) {
  TempDir dir;
  fs::create_directories(dir.path() / "frames");
  std::ofstream(dir.path() / "centernet.pb") << "not a protobuf";
  const ProcessRun r = run(dir.path(), "source: {kind: images, path: frames}\n" +
                                           centernet_detector("centernet.pb") + "target: {class: cup}\n");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, (dir.path() / "centernet.pb").string() + ": cannot be loaded by OpenCV DNN"))
      << r.err;
}

TEST(PerceptionProcess, AbsentCameraGivesInvalidSamplesWithTheReasonAndTheProcessStaysUp) {
  TempDir dir;
  const ProcessRun r =
      run(dir.path(),
          std::string("source: {kind: camera, device: /dev/video-ildvs-absent, reopen_period_s: 0.05}\n") +
              kColorDetector + "output: {features_log: features.jsonl}\n",
          "--frames 4");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.samples.size(), 4u) << r.err;
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const std::string& s = r.samples[i];
    const nlohmann::json& j = r.json[i];
    EXPECT_EQ(j["seq"], i + 1) << s;
    EXPECT_EQ(j["valid"], false) << s;
    EXPECT_TRUE(has(j["error"].get<std::string>(), "camera /dev/video-ildvs-absent: no such device")) << s;
  }
  // Logged once, not once per attempt.
  std::size_t count = 0;
  for (std::size_t p = r.err.find("no such device"); p != std::string::npos;
       p = r.err.find("no such device", p + 1)) {
    ++count;
  }
  EXPECT_EQ(count, 1u) << r.err;
}

TEST(PerceptionProcess, CorruptFramesAreInvalidSamplesThenAnExplicitLostThenReacquisition) {
  TempDir dir;
  const fs::path frames = dir.path() / "frames";
  fs::create_directories(frames);
  cv::imwrite((frames / "00.png").string(), frame_with_marker(100, 100));
  cv::imwrite((frames / "01.png").string(), frame_with_marker(104, 100));
  std::ofstream(frames / "02.png") << "\x89PNG truncated garbage";
  std::ofstream(frames / "03.jpg") << "not a jpeg";
  cv::imwrite((frames / "04.png").string(), frame_with_marker(200, 150));
  const ProcessRun r =
      run(dir.path(), "source: {kind: images, path: frames}\n" + std::string(kColorDetector) +
                          "output: {features_log: features.jsonl}\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.samples.size(), 5u) << r.err;
  const auto& j = r.json;
  EXPECT_EQ(j[0]["valid"], true) << r.samples[0];
  EXPECT_EQ(j[0]["state"], "acquired") << r.samples[0];
  // 60 x 40 at (100, 100) squares to 60 x 60 centred on v = 120: C1 = (100, 90).
  const std::vector<double> squared{100.0, 90.0, 100.0, 150.0, 160.0, 150.0, 160.0, 90.0};
  ASSERT_EQ(j[0]["squared_corners"].size(), squared.size()) << r.samples[0];
  for (std::size_t i = 0; i < squared.size(); ++i)
    EXPECT_NEAR(j[0]["squared_corners"][i].get<double>(), squared[i], kLogTolerance) << r.samples[0];
  EXPECT_EQ(j[1]["state"], "tracking") << r.samples[1];
  // The filter averages the two detections: u_min (100 + 104) / 2.
  EXPECT_NEAR(j[1]["filtered_corners"][0].get<double>(), 102.0, kLogTolerance) << r.samples[1];
  EXPECT_NEAR(j[1]["filtered_corners"][1].get<double>(), 90.0, kLogTolerance) << r.samples[1];
  EXPECT_EQ(j[2]["valid"], false) << r.samples[2];
  EXPECT_EQ(j[2]["state"], "missed") << r.samples[2];
  EXPECT_TRUE(has(j[2]["error"].get<std::string>(), "02.png: unreadable or corrupt image")) << r.samples[2];
  EXPECT_NEAR(j[2]["filtered_corners"][0].get<double>(), 0.0, kLogTolerance)
      << "invalid samples carry no corners";
  // but they say the filter still holds the two detections: a missed frame, not a lost target.
  EXPECT_EQ(j[2]["frames_in_filter"], 2) << r.samples[2];
  EXPECT_EQ(j[3]["valid"], false) << r.samples[3];
  EXPECT_EQ(j[3]["state"], "lost") << r.samples[3];
  EXPECT_EQ(j[3]["frames_in_filter"], 0) << r.samples[3];
  EXPECT_EQ(j[4]["valid"], true) << r.samples[4];
  EXPECT_EQ(j[4]["state"], "acquired") << r.samples[4];
  EXPECT_EQ(j[4]["frames_in_filter"], 1) << r.samples[4];
  EXPECT_TRUE(has(r.err, "target lost (seq 4)")) << r.err;
}

TEST(PerceptionProcess, VideoSourceWithAnnotatedVideoOutput) {
  TempDir dir;
  const fs::path video = dir.path() / "moving.avi";
  {
    cv::VideoWriter w(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {320, 240});
    ASSERT_TRUE(w.isOpened());
    for (int k = 0; k < 8; ++k)
      w.write(frame_with_marker(60 + 10 * k, 80));
  }
  const ProcessRun r =
      run(dir.path(), "source: {kind: video, path: moving.avi}\n" + std::string(kColorDetector) +
                          "filter_window: 4\n"
                          "output:\n"
                          "  features_log: features.jsonl\n"
                          "  annotate: video\n"
                          "  annotate_path: annotated.avi\n"
                          "  desired_corners: [130, 60, 130, 140, 210, 140, 210, 60]\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.samples.size(), 8u) << r.err;
  for (std::size_t i = 0; i < r.samples.size(); ++i)
    EXPECT_EQ(r.json[i]["valid"], true) << r.samples[i];
  // Frame 8 (k = 7): the window of 4 holds u_min 100, 110, 120, 130 (JPEG edges move a box by a pixel at
  // most).
  const std::string& last = r.samples.back();
  const nlohmann::json& last_json = r.json.back();
  ASSERT_TRUE(last_json.contains("filtered_corners")) << last;
  const double u1 = last_json["filtered_corners"][0].get<double>();
  EXPECT_NEAR(u1, 115.0, 1.0) << last;
  EXPECT_EQ(last_json["frames_in_filter"], 4) << last;
  cv::VideoCapture annotated((dir.path() / "annotated.avi").string());
  ASSERT_TRUE(annotated.isOpened());
  EXPECT_EQ(static_cast<int>(annotated.get(cv::CAP_PROP_FRAME_COUNT)), 8);
}

// A red 80 x 60 marker with black dots inside (corners for the optical flow; the colour detector's blob keeps
// its outline) at (x, y) on a grey 320 x 240 frame.
cv::Mat frame_with_dotted_marker(int x, int y) {
  cv::Mat img(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  cv::rectangle(img, cv::Rect(x, y, 80, 60), cv::Scalar(0, 0, 230), cv::FILLED);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c)
      cv::rectangle(img, cv::Rect(x + 8 + 20 * c, y + 8 + 18 * r, 6, 6), cv::Scalar(0, 0, 0), cv::FILLED);
  return img;
}

std::int64_t number_after(const nlohmann::json& sample, const std::string& key) {
  return sample.contains(key) ? sample[key].get<std::int64_t>() : -1;
}

std::uint64_t count_before(const std::string& text, const std::string& what) {
  const auto at = text.find(what);
  if (at == std::string::npos) return 0;
  const auto start = text.rfind(' ', at - 2);
  return std::stoull(text.substr(start + 1, at - start - 1));
}

// Tracking mode flow on a 30 fps video with a detector slowed to 0.1 s a frame: every frame is published,
// detections are fewer, and the box published for each frame is where the marker is in that frame (carried
// forward from the detection, not the detection's stale box).
TEST(PerceptionProcess, FlowTrackingPublishesEveryFrameWithBoxesOfTheirOwnFrame) {
  TempDir dir;
  const fs::path video = dir.path() / "moving.avi";
  const int frames = 45;
  const auto marker_x = [](int k) { return 40 + 3 * k; };
  {
    cv::VideoWriter w(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {320, 240});
    ASSERT_TRUE(w.isOpened());
    for (int k = 0; k < frames; ++k)
      w.write(frame_with_dotted_marker(marker_x(k), 90));
  }
  const ProcessRun r = run(
      dir.path(), "source: {kind: video, path: moving.avi, pace_fps: 30}\n" + std::string(kColorDetector) +
                      "tracking: {mode: flow, min_iou: 0.5, max_coast_frames: 15, detector_delay_s: 0.1}\n"
                      "filter_window: 4\n"
                      "output: {features_log: features.jsonl}\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.samples.size(), static_cast<std::size_t>(frames)) << r.err;
  // The detector takes one frame at a time, and each one at least 3 frame periods: fewer detections than
  // frames, but several.
  const std::uint64_t detections = count_before(r.err, "detections (");
  EXPECT_GE(detections, 2u) << r.err;
  EXPECT_LT(detections, static_cast<std::uint64_t>(frames)) << r.err;
  EXPECT_TRUE(has(r.err, "handoff: 0 tracked boxes dropped")) << r.err;
  std::size_t first_valid = r.samples.size();
  std::int64_t last_capture = 0;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const std::string& s = r.samples[k];
    const nlohmann::json& j = r.json[k];
    EXPECT_EQ(number_after(j, "seq"), static_cast<std::int64_t>(k + 1)) << s;
    const std::int64_t capture = number_after(j, "capture_mono_ns");
    EXPECT_GT(capture, last_capture) << "each sample carries its own frame's capture time: " << s;
    last_capture = capture;
    if (j["valid"] != true) {
      EXPECT_EQ(first_valid, r.samples.size()) << "once acquired, every frame has a box: " << s;
      continue;
    }
    if (first_valid == r.samples.size()) {
      first_valid = k;
      EXPECT_EQ(j["state"], "acquired") << s;
    } else {
      EXPECT_EQ(j["state"], "tracking") << s;
    }
    EXPECT_EQ(j["tracked"], true) << s;
    ASSERT_TRUE(j.contains("raw_box")) << s;
    EXPECT_NEAR(j["raw_box"][0].get<double>(), marker_x(static_cast<int>(k)), 2.0) << s;
    // The filter's time lies between the first filtered frame's capture and this one's.
    const std::int64_t filtered = number_after(j, "filtered_capture_mono_ns");
    EXPECT_LE(filtered, capture) << s;
    EXPECT_GE(filtered, number_after(r.json[std::max(first_valid, k >= 3 ? k - 3 : 0)], "capture_mono_ns"))
        << s;
  }
  EXPECT_LT(first_valid, static_cast<std::size_t>(frames / 2)) << r.err;
}

// The marker moves right 3 px a frame while the dots inside it scroll left 4 px a frame: the optical flow
// follows the dots (1 px a frame to the left), the colour detector the marker's outline. Each detection then
// disagrees with the tracked box of its frame, and the tracked box must be dropped, not averaged on.
TEST(PerceptionProcess, FlowTrackingDropsATrackedBoxThatDisagreesWithTheDetection) {
  TempDir dir;
  const fs::path video = dir.path() / "scrolling.avi";
  const int frames = 45;
  {
    cv::VideoWriter w(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {320, 240});
    ASSERT_TRUE(w.isOpened());
    for (int k = 0; k < frames; ++k) {
      cv::Mat img(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
      const cv::Rect marker(40 + 3 * k, 90, 80, 60);
      cv::rectangle(img, marker, cv::Scalar(0, 0, 230), cv::FILLED);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) {
          const int dx = ((20 * c - 4 * k) % 80 + 80) % 80;
          const cv::Rect dot = cv::Rect(marker.x + dx, marker.y + 8 + 18 * r, 6, 6) & marker;
          if (dot.area() > 0) cv::rectangle(img, dot, cv::Scalar(0, 0, 0), cv::FILLED);
        }
      w.write(img);
    }
  }
  const ProcessRun r = run(
      dir.path(), "source: {kind: video, path: scrolling.avi, pace_fps: 30}\n" + std::string(kColorDetector) +
                      "tracking: {mode: flow, min_iou: 0.8, max_coast_frames: 15, detector_delay_s: 0.1}\n"
                      "output: {features_log: features.jsonl}\n");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.samples.size(), static_cast<std::size_t>(frames)) << r.err;
  EXPECT_GE(count_before(r.err, "tracked boxes dropped"), 1u) << r.err;
  // A drop restarts the moving average: some sample after acquisition holds a single box again.
  bool restarted = false;
  bool acquired = false;
  for (const nlohmann::json& j : r.json) {
    if (acquired && j["state"] == "tracking" && j["frames_in_filter"] == 1) restarted = true;
    acquired = acquired || j["state"] == "acquired";
  }
  EXPECT_TRUE(restarted) << r.err;
}

// The shipped default (config/perception.yaml: NanoDet-416 with flow tracking) on a real video delivered at
// the camera's 30 fps, a pedestrian as the target: every frame is published with its own capture time, and
// the detector re-anchors the tracked box while frames keep coming. The rates themselves are benchmarks
// (bench_perception, docs/benchmarks.md), not asserted here.
TEST(PerceptionProcess, TheShippedDefaultPublishesEveryFrameOfAVideoAtCameraRate) {
  ILDVS_REQUIRE_FILE(nanodet_model(416));
  ILDVS_REQUIRE_FILE(sample_data_dir() / "vtest.avi");
  TempDir dir;
  PerceptionConfig c = load_perception_config((repo_config_dir() / "perception.yaml").string());
  ASSERT_EQ(c.detector.kind, DetectorConfig::Kind::nanodet);
  ASSERT_EQ(c.tracking.mode, TrackingConfig::Mode::flow);
  c.source = SourceConfig{};
  c.source.kind = SourceConfig::Kind::video;
  c.source.path = (sample_data_dir() / "vtest.avi").string();
  c.source.pace_fps = 30.0;
  c.target.class_name = "person";
  c.publish.kind = PublishConfig::Kind::none;
  c.output.features_log = (dir.path() / "features.jsonl").string();
  const int frames = 90;
  const ProcessRun r = run(dir.path(), config_yaml(c, "the shipped default on vtest.avi"),
                           "--frames " + std::to_string(frames));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.samples.size(), static_cast<std::size_t>(frames)) << r.err;
  EXPECT_TRUE(has(r.err, " 0 detector errors")) << r.err;
  const std::uint64_t detections = count_before(r.err, "detections (");
  EXPECT_GE(detections, 2u) << r.err;
  EXPECT_LT(detections, static_cast<std::uint64_t>(frames)) << "detection is not per frame: " << r.err;
  std::int64_t last_capture = 0;
  std::size_t valid = 0, tracked = 0;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const nlohmann::json& j = r.json[k];
    EXPECT_EQ(number_after(j, "seq"), static_cast<std::int64_t>(k + 1)) << r.samples[k];
    const std::int64_t capture = number_after(j, "capture_mono_ns");
    EXPECT_GT(capture, last_capture) << "each sample carries its own frame's capture time: " << r.samples[k];
    last_capture = capture;
    if (j["valid"] != true) continue;
    ++valid;
    EXPECT_EQ(j["class_id"], 0) << r.samples[k];
    EXPECT_EQ(j["image_width"], 768) << r.samples[k];
    if (j["tracked"] == true) ++tracked;
  }
  // The pedestrian is acquired and its box carried between detections. How many frames have one depends on
  // the detector's rate, so on the machine's load (an ASan build beside other tests lost it twice in 90
  // frames): the rate is the benchmark's to report, not this test's.
  EXPECT_GE(valid, 1u) << r.err;
  EXPECT_GE(tracked, 1u) << r.err;
}

TEST(PerceptionProcess, CenterNetOnTheVtestVideoTracksAPedestrian) {
  ILDVS_REQUIRE_FILE(centernet_model());
  ILDVS_REQUIRE_FILE(sample_data_dir() / "vtest.avi");
  TempDir dir;
  const ProcessRun r =
      run(dir.path(),
          "source: {kind: video, path: " + (sample_data_dir() / "vtest.avi").string() + "}\n" +
              centernet_detector(centernet_model().string()) +
              "target: {class: person, min_confidence: 0.4}\n"
              "publish: {kind: none}\n"
              "output: {features_log: features.jsonl, annotate: images, annotate_path: annotated}\n",
          "--frames 3");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.samples.size(), 3u) << r.err;
  EXPECT_EQ(r.json[0]["state"], "acquired") << r.samples[0];
  EXPECT_EQ(r.json[0]["class_id"], 0) << r.samples[0];
  EXPECT_EQ(r.json[1]["state"], "tracking") << r.samples[1];
  EXPECT_EQ(r.json[2]["state"], "tracking") << r.samples[2];
  EXPECT_EQ(r.json[2]["image_width"], 768) << r.samples[2];
  EXPECT_EQ(r.json[2]["image_height"], 576) << r.samples[2];
  EXPECT_TRUE(fs::exists(dir.path() / "annotated" / "frame_000003.jpg"));
  EXPECT_TRUE(has(r.err, "latency capture")) << r.err;
}

}  // namespace
}  // namespace ildvs::perception
