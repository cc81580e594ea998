#include "scripted_features.hpp"

#include <chrono>
#include <stdexcept>

#include "clock/clock.hpp"
#include "core/box_features.hpp"
#include "core/frames.hpp"
#include "dds/wire_pose.hpp"
#include "rt/periodic_wakeup.hpp"
#include "rt/rt_setup.hpp"
#include "sim/box_camera.hpp"

namespace ildvs::tools::fault {

using namespace std::chrono_literals;

ScriptedFeatures::ScriptedFeatures(const dds::Settings& settings, const ScriptedScene& scene)
    : scene_(scene),
      participant_(settings, "ildvs fault: scripted features", dds::Role::perception),
      writer_(participant_),
      status_(participant_),
      period_ns_(static_cast<std::int64_t>(1e9 / scene.rate_hz)) {
  thread_ = std::thread([this] { run(); });
}

ScriptedFeatures::~ScriptedFeatures() {
  stop_ = true;
  thread_.join();
}

void ScriptedFeatures::inject(Mutation mutation, int count) {
  std::lock_guard lock(mutex_);
  mutation_ = std::move(mutation);
  injected_at_ns_ = 0;
  injection_left_ = count;
}

msg::Features observed_sample(const sim::PointScene& object, const CameraIntrinsics& camera,
                              const Pose& base_T_cam, const char* class_label) {
  msg::Features f{};
  f.image_width = static_cast<std::uint32_t>(camera.width);
  f.image_height = static_cast<std::uint32_t>(camera.height);
  (void)msg::set_text(f.class_label, class_label);
  f.confidence = 0.9;
  f.frames_in_filter = 1;
  const auto corners = sim::observe_box(object, camera, base_T_cam);
  f.valid = corners.has_value();
  if (corners) {
    const Box b = box_from_corners(*corners);
    f.raw_box[0] = b.u_min;
    f.raw_box[1] = b.v_min;
    f.raw_box[2] = b.u_max;
    f.raw_box[3] = b.v_max;
    for (int i = 0; i < 8; ++i)
      f.squared_corners[i] = f.filtered_corners[i] = (*corners)[i];
  }
  return f;
}

bool ScriptedFeatures::good_sample(msg::Features& f) {
  msg::Status st{};
  while (status_.take(st)) {
    measured_ = dds::pose_from_wire(st.pose_measured);
    have_pose_ = measured_.orientation.norm() > 0.5;
  }
  if (!have_pose_) return false;
  f = observed_sample(scene_.object, scene_.camera, compose(measured_, scene_.ee_T_cam), "scripted");
  return true;
}

void ScriptedFeatures::run() {
  // Above the machine's ordinary load, below the control thread (80), as a perception process on a robot PC
  // would be: a compile job on the same machine starved this thread past the 100 ms features timeout once,
  // and the hold that followed was not the fault under test. Not permitted (no CAP_SYS_NICE): as it is.
  rt::Report ignored;
  rt::configure_thread({.priority = 40}, ignored);
  std::int64_t next = clock::monotonic_ns();
  msg::Features previous{};
  while (!stop_) {
    next += period_ns_.load();
    rt::sleep_until(next);
    msg::Features f;
    if (silent_ || !good_sample(f)) continue;
    const auto publish = [&](msg::Features& s) {
      s.seq = ++seq_;
      s.stamp_ns = clock::realtime_ns();
      s.capture_mono_ns = clock::monotonic_ns();
    };
    publish(f);
    if (injection_left_ > 0) {
      msg::Features bad = f;
      {
        std::lock_guard lock(mutex_);
        mutation_(bad, previous);
      }
      if (injected_at_ns_ == 0) injected_at_ns_ = clock::realtime_ns();
      writer_.write(bad);
      ++published_;
      --injection_left_;
      // Keep-last-1 best effort: the reader gets this sample before the good one that follows.
      std::this_thread::sleep_for(2ms);
      publish(f);
    }
    writer_.write(f);
    ++published_;
    previous = f;
  }
}

}  // namespace ildvs::tools::fault
