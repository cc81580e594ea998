// The simulated camera as a perception source: the colour detector finds the rendered object where the
// geometry puts it, frames without a (fresh) pose are explicit errors, bad world files are config errors
// naming file, line and key, and the binary publishes the rendered object's box.
#include "sim_source.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/frames.hpp"
#include "detector.hpp"
#include "perception_config.hpp"
#include "sim/scene.hpp"
#include "support/box_near.hpp"
#include "test_files.hpp"

namespace ildvs::perception {
namespace {

namespace fs = std::filesystem;

const char* kWorld = R"(camera:
  fx: 600.0
  fy: 600.0
  cx: 320.0
  cy: 240.0
  width: 640
  height: 480
  ee_T_cam: {position_m: [0.08, -0.04, -0.06], quaternion_wxyz: [0.7071067811865476, 0.0, 0.0, 0.7071067811865476]}
table: {height_m: 0.0, centre_m: [0.5, -0.35], size_m: [1.2, 1.2], checker_m: 0.05}
object: {shape: box, size_m: [0.10, 0.046, 0.04], position_m: [0.52, -0.355], yaw_rad: 1.2, colour_bgr: [40, 40, 200]}
)";

const char* kSimDetector =
    "detector: {kind: color, confidence: 0.2, color: {hue_min: 170, hue_max: 10, sat_min: 120, val_min: 60, "
    "class_name: mouse}}\n"
    "target: {class: mouse, min_confidence: 0.2}\n"
    "publish: {kind: none}\n";

class FakePoseFeed final : public PoseFeed {
 public:
  std::optional<TimedPose> pose;
  std::optional<TimedPose> latest() override { return pose; }
  std::string describe() const override { return "fake pose feed"; }
};

PerceptionConfig sim_config(const fs::path& dir, const std::string& source_extra = "") {
  std::ofstream(dir / "world.yaml") << kWorld;
  return parse_perception_config(
      "source: {kind: sim, scene: world.yaml, fps: 1000" + source_extra + "}\n" + kSimDetector,
      (dir / "p.yaml").string(), dir.string());
}

// The end-effector pose that puts the camera at `eye` looking straight down, image turned by `roll`.
Pose ee_above(const sim::SimWorld& w, const Eigen::Vector3d& eye, double roll) {
  const Pose base_T_cam{eye, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())) *
                                 Eigen::Quaterniond(Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()))};
  return compose(base_T_cam, inverse(w.camera.ee_T_cam));
}

TEST(SimSource, ColourDetectorFindsTheRenderedObjectWhereTheGeometryPutsIt) {
  TempDir dir;
  const PerceptionConfig c = sim_config(dir.path());
  auto feed = std::make_unique<FakePoseFeed>();
  FakePoseFeed* poses = feed.get();
  auto source = make_sim_source(c.source, std::move(feed));
  auto detector = make_detector(c.detector);
  const auto& w = c.source.sim.world;
  int checked = 0;
  for (const double height : {0.25, 0.35, 0.5}) {
    for (const double roll : {0.0, 0.7, 2.0}) {
      for (const double dx : {-0.06, 0.0, 0.05}) {
        const Pose ee = ee_above(w, Eigen::Vector3d(0.52 + dx, -0.355 + dx / 2, height), roll);
        poses->pose = TimedPose{ee, clock::realtime_ns()};
        Frame f;
        ASSERT_EQ(source->read(f).status, ReadStatus::frame);
        ASSERT_EQ(f.image.cols, 640);
        DetectorTiming timing;
        const auto detections = detector->detect(f.image, timing);
        ASSERT_EQ(detections.size(), 1u) << "height " << height << " roll " << roll;
        const auto expected = sim::visible_box(w.scene, w.camera.intrinsics, compose(ee, w.camera.ee_T_cam));
        ASSERT_TRUE(expected);
        const auto& b = detections[0].box;
        EXPECT_TRUE(test::box_near(b, *expected, 1.5));
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 27);
}

TEST(SimSource, NoPoseOrAStalePoseIsAnErrorFrameNamingWhy) {
  TempDir dir;
  const PerceptionConfig c = sim_config(dir.path(), ", pose_timeout_s: 0.1");
  auto feed = std::make_unique<FakePoseFeed>();
  FakePoseFeed* poses = feed.get();
  auto source = make_sim_source(c.source, std::move(feed));
  Frame f;
  ReadResult r = source->read(f);
  EXPECT_EQ(r.status, ReadStatus::error);
  EXPECT_NE(r.error.find("no robot pose yet"), std::string::npos) << r.error;
  poses->pose = TimedPose{Pose{Eigen::Vector3d(0.5, -0.35, 0.4), Eigen::Quaterniond::Identity()},
                          clock::realtime_ns() - 300'000'000};
  r = source->read(f);
  EXPECT_EQ(r.status, ReadStatus::error);
  EXPECT_NE(r.error.find("0.3"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("pose_timeout_s"), std::string::npos) << r.error;
}

TEST(SimSource, BadWorldFilesAreConfigErrorsNamingFileLineAndKey) {
  TempDir dir;
  const auto attempt = [&](const std::string& world, const std::string& source = "scene: world.yaml") {
    std::ofstream(dir.path() / "world.yaml") << world;
    try {
      parse_perception_config("source: {kind: sim, " + source + "}\n" + kSimDetector,
                              (dir.path() / "p.yaml").string(), dir.path().string());
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string w = kWorld;
  EXPECT_NE(attempt("").find("world.yaml:1: the top level must be a map"), std::string::npos);
  const std::string e0 = attempt("table: {height_m: 0, centre_m: [0, 0], size_m: [1, 1]}\n");
  EXPECT_NE(e0.find("camera"), std::string::npos) << e0;
  std::string bad_shape = w;
  bad_shape.replace(bad_shape.find("shape: box"), 10, "shape: cone");
  const std::string e1 = attempt(bad_shape);
  EXPECT_NE(e1.find("world.yaml:10: object.shape"), std::string::npos) << e1;
  const std::string e2 = attempt(w + "lights: {}\n");
  EXPECT_NE(e2.find("lights"), std::string::npos) << e2;
  const std::string e3 = attempt(w, "scene: nowhere.yaml");
  EXPECT_NE(e3.find("source.scene"), std::string::npos) << e3;
  const std::string e4 = attempt(w, "scene: world.yaml, pose_from: fixed");
  EXPECT_NE(e4.find("fixed_pose"), std::string::npos) << e4;
}

}  // namespace
}  // namespace ildvs::perception
