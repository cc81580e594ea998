// The fault suite's features writer: real Features_ samples over DDS at a camera rate, computed from a point
// scene (a square on the object's top face) seen from the robot's pose as the controller reports it in
// Status_, so the loop closes through DDS with boxes exactly like a detector's. Being the controller's one
// features writer, it is also where the suite puts the bad samples: each injected sample is a good one that
// a mutation spoils, published between good ones so that servoing stays fresh and only the fault differs.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

#include "core/camera.hpp"
#include "core/types.hpp"
#include "dds/entity.hpp"
#include "dds/settings.hpp"
#include "sim/point_servo.hpp"

namespace ildvs::tools::fault {

struct ScriptedScene {
  sim::PointScene object;
  CameraIntrinsics camera;
  Pose ee_T_cam;
  double rate_hz = 30.0;
};

// A detector's sample of `object` seen by `camera` at `base_T_cam`: its box and corners (squared and filtered
// alike) when in view (valid), else an invalid sample; confidence 0.9, one frame in the filter. Sequence
// number and stamps are left to the publisher. Also the integration tests' scripted perception's.
msg::Features observed_sample(const sim::PointScene& object, const CameraIntrinsics& camera,
                              const Pose& base_T_cam, const char* class_label);

// Spoils a good sample; `previous` is the last sample published before it.
using Mutation = std::function<void(msg::Features& sample, const msg::Features& previous)>;

class ScriptedFeatures {
 public:
  // Starts publishing on its own participant. Throws std::runtime_error when DDS cannot be set up.
  ScriptedFeatures(const dds::Settings& settings, const ScriptedScene& scene);
  ~ScriptedFeatures();
  ScriptedFeatures(const ScriptedFeatures&) = delete;
  ScriptedFeatures& operator=(const ScriptedFeatures&) = delete;

  // Stop publishing and stay alive (the writer's liveliness stays asserted), or publish again.
  void set_silent(bool silent) { silent_ = silent; }
  // Publish at this rate from now on (a storm: good samples, fresh sequence numbers).
  void set_rate(double rate_hz) { period_ns_ = static_cast<std::int64_t>(1e9 / rate_hz); }
  // The next `count` samples are spoiled by `mutation`, each followed by a good one. Returns at once; the
  // CLOCK_REALTIME stamp of the first spoiled sample's publication is injected_at_ns() once it went out.
  void inject(Mutation mutation, int count);
  bool injection_done() const { return injection_left_ == 0 && injected_at_ns_ != 0; }
  std::int64_t injected_at_ns() const { return injected_at_ns_; }
  std::uint64_t published() const { return published_; }
  std::uint64_t last_seq() const { return seq_; }

 private:
  void run();
  bool good_sample(msg::Features& out);

  ScriptedScene scene_;
  dds::Participant participant_;
  dds::Writer<msg::Features> writer_;
  dds::Reader<msg::Status> status_;
  std::atomic<bool> stop_{false};
  std::atomic<bool> silent_{false};
  std::atomic<std::int64_t> period_ns_;
  std::mutex mutex_;  // guards mutation_ (the suite's thread sets it, the publisher applies it)
  Mutation mutation_;
  std::atomic<int> injection_left_{0};
  std::atomic<std::int64_t> injected_at_ns_{0};
  std::atomic<std::uint64_t> published_{0};
  std::atomic<std::uint64_t> seq_{0};
  bool have_pose_ = false;
  Pose measured_;
  std::thread thread_;
};

}  // namespace ildvs::tools::fault
