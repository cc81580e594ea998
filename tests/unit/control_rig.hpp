// A closed loop around the pure controller for unit tests: a simulated clock, the loopback robot driven by
// it, and a camera that observes a point scene from the robot's pose at 30 Hz (sim::observe_box), screened
// like the daemon screens DDS samples. No threads, no processes.
#pragma once

#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <optional>

#include "bus/loopback_robot.hpp"
#include "control/controller.hpp"
#include "core/frames.hpp"
#include "core/so3.hpp"
#include "sim/box_camera.hpp"

namespace ildvs::test {

inline std::int64_t g_sim_now_ns = 1'000'000'000;
inline std::int64_t sim_clock() noexcept {
  return g_sim_now_ns;
}

inline Pose goal_pose() {
  Pose p;
  p.position = Eigen::Vector3d(0.0, 0.0, -0.30);
  return p;
}

inline Pose start_pose() {
  Pose p;
  p.position = Eigen::Vector3d(0.04, -0.03, -0.38);
  p.orientation = from_rotation_vector(Eigen::Vector3d(0.0, 0.0, 0.15));
  return p;
}

inline control::ControllerConfig rig_config() {
  control::ControllerConfig c;
  c.rate_hz = 1000.0;
  c.scheme.scheme = Scheme::dvs;
  c.scheme.split = SigmaSplit::paper;
  c.scheme.law.lambda = 1.0;
  c.scheme.camera = {600.0, 600.0, 320.0, 240.0, 640, 480};
  c.scheme.depth = DepthPolicy::from_object_size(0.10);
  c.scheme.ee_T_cam = Pose::identity();
  c.desired = *sim::observe_box(sim::square_target(0.10), c.scheme.camera, goal_pose());
  c.feature_timeout_s = 0.1;
  c.converge_eta_px = 2.0;
  c.converge_dwell_s = 0.3;
  c.hold_decel_s = 0.5;
  c.feedback_timeout_s = 0.02;
  c.gate.linear = {0.25, Eigen::Vector3d::Constant(0.2), 1.0, 50.0};
  c.gate.angular = {0.6, Eigen::Vector3d::Constant(0.5), 2.0, 100.0};
  c.gate.workspace = {Eigen::Vector3d(-0.5, -0.5, -0.8), Eigen::Vector3d(0.5, 0.5, -0.1)};
  return c;
}

class ControlRig {
 public:
  explicit ControlRig(const control::ControllerConfig& config = rig_config(),
                      control::SigmaSource* sigma = nullptr, const Pose& start = start_pose())
      : robot_(robot_config(start), &sim_clock), controller_(config, sigma) {
    limits_.image_width = config.scheme.camera.width;
    limits_.image_height = config.scheme.camera.height;
    limits_.margin_px = 0.0;
  }

  // One control period: camera frame if due, robot feedback, controller step, command to the robot.
  void cycle() {
    g_sim_now_ns += period_ns();
    if (camera_on && g_sim_now_ns >= next_frame_ns_) {
      next_frame_ns_ = g_sim_now_ns + frame_period_ns;
      FeatureSample s;
      s.seq = ++camera_sequence_;
      s.capture_mono_ns = g_sim_now_ns;
      s.received_mono_ns = g_sim_now_ns;
      s.image_width = 640;
      s.image_height = 480;
      // With a lag, the corners describe the view of `features_lag_s` ago, as perception's moving average
      // does, and say so in filtered_capture_mono_ns.
      const Pose seen_from = pose_ago(features_lag_s);
      if (features_lag_s > 0.0)
        s.filtered_capture_mono_ns = g_sim_now_ns - static_cast<std::int64_t>(features_lag_s * 1e9);
      const auto corners = sim::observe_box(scene, controller_.config().scheme.camera,
                                            compose(seen_from, controller_.config().scheme.ee_T_cam));
      s.valid = corners.has_value() && !target_lost;
      if (s.valid) {
        s.filtered_corners = *corners;
        s.raw_box = box_from_corners(*corners);  // the point scene's box is square already
      }
      if (tamper) tamper(s);
      last_verdict = control::screen_features(s, g_sim_now_ns, accepted_sequence_, limits_);
      if (!control::is_rejection(last_verdict)) {
        features_ = s;
        features_present_ = true;
        accepted_sequence_ = s.seq;
        last_capture_ns = s.capture_mono_ns;
      } else {
        ++rejected;
      }
    }
    control::CycleInput in;
    in.now_ns = g_sim_now_ns;
    in.features_present = features_present_;
    in.features = features_;
    in.perception_alive = perception_alive;
    in.features_source_changes = features_source_changes;
    in.feedback_new = robot_.poll(in.feedback);
    in.bus = robot_.health();
    in.late_ns = late_ns_;
    in.overrun = late_ns_ > period_ns();
    late_ns_ = 0;
    const control::CycleOutput out = controller_.step(in);
    past_.push_back({g_sim_now_ns, robot_.measured()});
    while (past_.size() > 20000)
      past_.pop_front();
    last_command = out.command;
    robot_.send(out.command);
    if (out.bus_reset) robot_.reset();
  }

  // The RT thread stalls for `ns`: the clock (and the robot) move on, and the next cycle starts that late.
  void stall(std::int64_t ns) {
    g_sim_now_ns += ns;
    late_ns_ = ns;
  }

  // Runs until pred() or max_s simulated seconds; true when pred() became true.
  bool run_until(const std::function<bool()>& pred, double max_s) {
    const auto end = g_sim_now_ns + static_cast<std::int64_t>(max_s * 1e9);
    while (g_sim_now_ns < end) {
      cycle();
      if (pred()) return true;
    }
    return false;
  }
  void run_for(double s) {
    run_until([] { return false; }, s);
  }
  bool run_until_state(control::State s, double max_s) {
    return run_until([&] { return controller_.state() == s; }, max_s);
  }

  control::Controller& controller() { return controller_; }
  const FeatureSample& features() const { return features_; }
  const control::ControlStatus& status() const { return controller_.status(); }
  bus::LoopbackRobot& robot() { return robot_; }
  std::int64_t period_ns() const {
    return static_cast<std::int64_t>(std::llround(1e9 / controller_.config().rate_hz));
  }

  // What the camera sees: the truth at the robot's pose now (no lag).
  std::optional<CornerFeatures> view_now() const {
    return sim::observe_box(scene, controller_.config().scheme.camera,
                            compose(robot_.measured(), controller_.config().scheme.ee_T_cam));
  }

  sim::PointScene scene = sim::square_target(0.10);
  bool camera_on = true;
  double features_lag_s = 0.0;
  bool target_lost = false;
  bool perception_alive = true;
  std::uint64_t features_source_changes = 0;  // another features writer took over as the source
  std::int64_t frame_period_ns = 33'333'333;
  std::function<void(FeatureSample&)> tamper;
  control::Verdict last_verdict = control::Verdict::accepted;
  int rejected = 0;
  std::int64_t last_capture_ns = 0;
  bus::RobotCommand last_command;

 private:
  static bus::LoopbackRobotConfig robot_config(const Pose& start) {
    bus::LoopbackRobotConfig r;
    r.initial = start;
    r.time_constant_s = 0.01;
    return r;
  }

  Pose pose_ago(double lag_s) const {
    const auto t = g_sim_now_ns - static_cast<std::int64_t>(lag_s * 1e9);
    for (auto it = past_.rbegin(); it != past_.rend(); ++it)
      if (it->first <= t) return it->second;
    return past_.empty() ? robot_.measured() : past_.front().second;
  }

  bus::LoopbackRobot robot_;
  control::Controller controller_;
  std::deque<std::pair<std::int64_t, Pose>> past_;
  control::FeatureLimits limits_;
  bool features_present_ = false;
  FeatureSample features_;
  std::uint64_t camera_sequence_ = 0;
  std::uint64_t accepted_sequence_ = 0;
  std::int64_t late_ns_ = 0;
  std::int64_t next_frame_ns_ = 0;
};

}  // namespace ildvs::test
