#include "sim_source.hpp"

#include <cstdio>

#include "core/frames.hpp"
#include "pacer.hpp"
#include "sim/render.hpp"

namespace ildvs::perception {
namespace {

class SimFrameSource final : public FrameSource {
 public:
  SimFrameSource(const SourceConfig& c, std::unique_ptr<PoseFeed> poses)
      : c_(c), poses_(std::move(poses)), pacer_(c.fps) {}

  ReadResult read(Frame& f) override {
    pacer_.wait();
    f.index = index_++;
    f.origin = "sim";
    const auto pose = poses_->latest();
    f.stamp_ns = clock::realtime_ns();
    f.capture_mono_ns = clock::monotonic_ns();
    if (!pose) return {ReadStatus::error, "sim: no robot pose yet (waiting for " + poses_->describe() + ")"};
    const double age_s = static_cast<double>(f.stamp_ns - pose->stamp_ns) * 1e-9;
    if (age_s > c_.sim.pose_timeout_s) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "sim: robot pose is %.3f s old (> pose_timeout_s %.3f s): not rendered", age_s,
                    c_.sim.pose_timeout_s);
      return {ReadStatus::error, text};
    }
    const auto& world = c_.sim.world;
    sim::render(world.scene, world.camera.intrinsics, compose(pose->base_T_ee, world.camera.ee_T_cam),
                image_);
    // The loop is done with a frame (annotation clones it) before it reads the next: one buffer serves all.
    f.image = image_;
    return {ReadStatus::frame, {}};
  }

  std::string describe() const override {
    const auto& k = c_.sim.world.camera.intrinsics;
    return "sim " + c_.sim.scene + " " + std::to_string(k.width) + "x" + std::to_string(k.height) + " @ " +
           std::to_string(c_.fps) + " fps, " + poses_->describe();
  }

 private:
  SourceConfig c_;
  std::unique_ptr<PoseFeed> poses_;
  Pacer pacer_;
  cv::Mat image_;
  std::uint64_t index_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> make_sim_source(const SourceConfig& config, std::unique_ptr<PoseFeed> poses) {
  return std::make_unique<SimFrameSource>(config, std::move(poses));
}

}  // namespace ildvs::perception
