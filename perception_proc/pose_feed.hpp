// Where the simulated camera's end effector is: the pose the controller measures and reports on
// rt/ildvs/status (pose_measured), or a fixed pose (a still view of the scene, for bring-up and tests).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/types.hpp"

namespace ildvs::perception {

struct TimedPose {
  Pose base_T_ee;
  std::int64_t stamp_ns = 0;  // CLOCK_REALTIME of the measurement (the status sample's source timestamp)
};

class PoseFeed {
 public:
  virtual ~PoseFeed() = default;
  // The newest pose received so far; nullopt before the first. Never blocks.
  virtual std::optional<TimedPose> latest() = 0;
  virtual std::string describe() const = 0;
};

// Reads rt/ildvs/status with the DDS settings at `dds_settings_path` (empty: the DDS layer's default lookup).
// Throws std::runtime_error (config::ConfigError for a bad settings file) when DDS cannot be set up.
std::unique_ptr<PoseFeed> make_status_pose_feed(const std::string& dds_settings_path);

// Always `base_T_ee`, stamped now.
std::unique_ptr<PoseFeed> make_fixed_pose_feed(const Pose& base_T_ee);

}  // namespace ildvs::perception
