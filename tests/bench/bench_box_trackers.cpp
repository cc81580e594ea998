// Per-frame cost of the box trackers that could carry a box between detections (issue 15): OpenCV's KCF, MIL
// and CSRT (opencv_tracking, libopencv-contrib) against ildvs-perception's FlowBoxTracker (sparse optical
// flow, grey conversion included), on opencv-doc's vtest.avi resized to 640 x 480, one pedestrian-sized box.
// Only the cost is compared here; the flow tracker's accuracy is tested in
// tests/perception/flow_tracking_test.cpp.
//
// usage: bench_box_trackers [--frames N (default 60)]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <opencv2/imgproc.hpp>
#include <opencv2/tracking.hpp>
#include <opencv2/videoio.hpp>
#include <vector>

#include "../perception/test_files.hpp"
#include "cli/args.hpp"
#include "flow_box_tracker.hpp"

namespace {

struct Cost {
  double median_ms = 0, p90_ms = 0;
};

Cost time_frames(std::size_t count, const std::function<void(std::size_t)>& step) {
  std::vector<double> ms;
  for (std::size_t k = 1; k < count; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    step(k);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  return {ms[ms.size() / 2], ms[ms.size() * 9 / 10]};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ildvs::perception;
  int frames = 60;
  ildvs::cli::ArgParser args(
      "bench_box_trackers",
      "Per-frame cost of OpenCV's KCF/MIL/CSRT trackers and the optical-flow box tracker.");
  args.option("--frames", frames, "frames of vtest.avi to track over (>= 3)");
  if (auto code = args.parse(argc, argv)) return *code;
  if (frames < 3) {
    std::fprintf(stderr, "bench_box_trackers: --frames must be >= 3\n");
    return 2;
  }
  cv::VideoCapture cap((sample_data_dir() / "vtest.avi").string());
  std::vector<cv::Mat> images;
  for (cv::Mat m; static_cast<int>(images.size()) < frames && cap.read(m);) {
    cv::Mat r;
    cv::resize(m, r, {640, 480});
    images.push_back(r);
  }
  if (images.size() < 3) {
    std::fprintf(stderr, "bench_box_trackers: %s: not found or too short (opencv-doc)\n",
                 (sample_data_dir() / "vtest.avi").c_str());
    return 1;
  }
  const cv::Rect box(260, 160, 120, 160);
  std::printf("| tracker | median ms/frame | p90 ms/frame |\n|---|---|---|\n");
  const auto opencv_tracker = [&](const char* name, cv::Ptr<cv::Tracker> t) {
    t->init(images[0], box);
    cv::Rect b;
    const Cost c = time_frames(images.size(), [&](std::size_t k) { t->update(images[k], b); });
    std::printf("| %s | %.2f | %.2f |\n", name, c.median_ms, c.p90_ms);
  };
  opencv_tracker("KCF", cv::TrackerKCF::create());
  opencv_tracker("MIL", cv::TrackerMIL::create());
  opencv_tracker("CSRT", cv::TrackerCSRT::create());
  FlowBoxTracker flow({64, 6});
  cv::Mat gray;
  cv::cvtColor(images[0], gray, cv::COLOR_BGR2GRAY);
  if (!flow.anchor(gray, ildvs::Box{260, 160, 380, 320})) return 1;
  const Cost c = time_frames(images.size(), [&](std::size_t k) {
    cv::cvtColor(images[k], gray, cv::COLOR_BGR2GRAY);
    if (!flow.advance(gray)) flow.anchor(gray, ildvs::Box{260, 160, 380, 320});
  });
  std::printf("| flow (FlowBoxTracker, grey conversion included) | %.2f | %.2f |\n", c.median_ms, c.p90_ms);
  return 0;
}
