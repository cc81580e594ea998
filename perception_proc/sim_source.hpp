// The simulated camera as a frame source: every frame renders the configured world (sim/render.hpp) from the
// camera pose base_T_ee ∘ ee_T_cam, with base_T_ee the newest pose of a PoseFeed (the robot's measured pose
// from the controller) and ee_T_cam the world file's camera mounting. Frames come at `fps`. Without a pose,
// or with one older than `pose_timeout_s`, the frame is an error (an explicit invalid sample), never a
// picture from a guessed pose.
#pragma once

#include <memory>

#include "frame_source.hpp"
#include "pose_feed.hpp"

namespace ildvs::perception {

std::unique_ptr<FrameSource> make_sim_source(const SourceConfig& config, std::unique_ptr<PoseFeed> poses);

}  // namespace ildvs::perception
