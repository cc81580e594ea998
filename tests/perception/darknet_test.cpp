// Loading and decoding of Darknet models through OpenCV DNN, with tiny cfg + weights files the test writes
// itself: a 1x1 convolution whose weights are zero and whose biases are chosen, after a max-pool that shrinks
// the grid to one cell, so the raw head values (and therefore the decoded box and scores) are known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <vector>

#include "darknet_files.hpp"
#include "detector.hpp"
#include "test_files.hpp"

namespace ildvs::perception {
namespace {

namespace fs = std::filesystem;

void write_weights(const fs::path& path, const std::vector<float>& biases, int channels) {
  write_darknet_weights(path, {{static_cast<int>(biases.size()), channels, 1, false, biases}});
}

constexpr const char* kNetHead =
    "[net]\nwidth=64\nheight=64\nchannels=3\n\n"
    "[maxpool]\nsize=64\nstride=64\n\n"
    "[convolutional]\nsize=1\nstride=1\npad=0\nfilters=7\nactivation=linear\n\n";

DetectorConfig darknet_config(const fs::path& dir) {
  DetectorConfig c;
  c.kind = DetectorConfig::Kind::yolo;
  c.layout = vision::YoloLayout::darknet;
  c.darknet_cfg = (dir / "tiny.cfg").string();
  c.model = (dir / "tiny.weights").string();
  c.class_names = {"cup", "mouse"};
  c.input_width = c.input_height = 64;
  c.confidence = 0.25;
  c.threads = 1;
  return c;
}

TEST(DarknetDetector, Yolov2RegionLayerDecodesToTheBoxTheBiasesEncode) {
  TempDir dir;
  // [region] (yolov2-tiny): x = (col + σ(tx)) / grid, w = anchor · exp(tw) / grid, objectness σ(to), class
  // probabilities softmax(tc) times objectness.
  std::ofstream(dir.path() / "tiny.cfg")
      << kNetHead
      << "[region]\nanchors=1,1\nbias_match=1\nclasses=2\ncoords=4\nnum=1\nsoftmax=1\nthresh=0.1\n";
  const float tw = std::log(0.5f), to = 2.0f, tc1 = std::log(3.0f);
  write_weights(dir.path() / "tiny.weights", {0.0f, 0.0f, tw, tw, to, 0.0f, tc1}, 3);
  auto det = make_detector(darknet_config(dir.path()));

  // A 200 x 100 frame stretched into 64 x 64: the box (0.25..0.75 of the input) maps to 50..150 x 25..75.
  DetectorTiming t;
  const auto d = det->detect(cv::Mat(100, 200, CV_8UC3, cv::Scalar(40, 80, 120)), t);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].class_id, 1);
  const double objectness = 1.0 / (1.0 + std::exp(-2.0));
  EXPECT_NEAR(d[0].confidence, 0.75 * objectness, 1e-4);
  EXPECT_NEAR(d[0].box.u_min, 50.0, 1e-3);
  EXPECT_NEAR(d[0].box.u_max, 150.0, 1e-3);
  EXPECT_NEAR(d[0].box.v_min, 25.0, 1e-3);
  EXPECT_NEAR(d[0].box.v_max, 75.0, 1e-3);
  EXPECT_GT(t.inference_ns, 0);
}

TEST(DarknetDetector, Yolov3YoloLayerUsesPixelAnchorsAndSigmoidClasses) {
  TempDir dir;
  // [yolo] (yolov3/v4-tiny): w = anchor_px · exp(tw) / net width; class score σ(tc) · objectness.
  std::ofstream(dir.path() / "tiny.cfg") << kNetHead << "[yolo]\nmask=0\nanchors=32,16\nclasses=2\nnum=1\n";
  const float tc0 = 1.0f, tc1 = -1.0f, to = 3.0f;
  write_weights(dir.path() / "tiny.weights", {0.0f, 0.0f, 0.0f, 0.0f, to, tc0, tc1}, 3);
  auto det = make_detector(darknet_config(dir.path()));
  DetectorTiming t;
  const auto d = det->detect(cv::Mat(64, 64, CV_8UC3, cv::Scalar::all(0)), t);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].class_id, 0);
  const auto sigmoid = [](double x) { return 1.0 / (1.0 + std::exp(-x)); };
  EXPECT_NEAR(d[0].confidence, sigmoid(3.0) * sigmoid(1.0), 1e-4);
  // Centre (32, 32), 32 x 16 px.
  EXPECT_NEAR(d[0].box.u_min, 16.0, 1e-3);
  EXPECT_NEAR(d[0].box.u_max, 48.0, 1e-3);
  EXPECT_NEAR(d[0].box.v_min, 24.0, 1e-3);
  EXPECT_NEAR(d[0].box.v_max, 40.0, 1e-3);
}

TEST(DarknetDetector, ClassCountMismatchFailsAtLoadNamingTheFiles) {
  TempDir dir;
  std::ofstream(dir.path() / "tiny.cfg")
      << kNetHead
      << "[region]\nanchors=1,1\nbias_match=1\nclasses=2\ncoords=4\nnum=1\nsoftmax=1\nthresh=0.1\n";
  write_weights(dir.path() / "tiny.weights", {0, 0, 0, 0, 0, 0, 0}, 3);
  DetectorConfig c = darknet_config(dir.path());
  c.class_names = {"a", "b", "c"};  // the names file says 3, the net has 2
  try {
    make_detector(c);
    FAIL() << "expected a load error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("tiny.cfg"), std::string::npos) << what;
    EXPECT_NE(what.find("darknet output must be N x 8 for 3 classes, got 1x7"), std::string::npos) << what;
  }
}

TEST(DarknetDetector, TruncatedWeightsAreALoadErrorNotACrash) {
  TempDir dir;
  std::ofstream(dir.path() / "tiny.cfg")
      << kNetHead
      << "[region]\nanchors=1,1\nbias_match=1\nclasses=2\ncoords=4\nnum=1\nsoftmax=1\nthresh=0.1\n";
  std::ofstream(dir.path() / "tiny.weights", std::ios::binary) << "short";
  EXPECT_THROW(make_detector(darknet_config(dir.path())), std::runtime_error);
}

}  // namespace
}  // namespace ildvs::perception
