// Box corners carried from the camera pose they were seen from to another camera pose (docs/design.md §3.1,
// the features' lag). The perception pipeline averages the squared box over the last N detections, so the
// corners the controller receives describe the object as seen at the window's mean capture time, up to a
// second ago at the paper's 50 frames: while the camera moves, that lag alone stalls the primary task (the
// law corrects an error the camera has already left behind). Moving the corners with the camera's measured
// motion since that time removes the lag without shortening the filter.
//
// Model: each corner is a point at the depth the interaction matrix uses (the same assumption as L, so the
// transport is exact for the motions L is exact for, rotations at any depth included); the moved corners are
// refitted to an axis-aligned square box like the pipeline's, so the result is again a valid corner vector.
#pragma once

#include "core/camera.hpp"
#include "core/interaction.hpp"

namespace ildvs {

struct TransportResult {
  CornerFeatures corners = CornerFeatures::Zero();
  Status status = Status::ok;  // bad_depth: the policy gave no depth, or a moved corner is behind the camera
};

// now_T_then: the camera pose the corners were seen from, in the frame of the camera pose they are wanted for
// (inverse(base_T_cam_now) ∘ base_T_cam_then). Any failure returns a zero result with its status.
TransportResult transport_corners(const CornerFeatures& corners, const Pose& now_T_then,
                                  const CameraIntrinsics& camera, const DepthPolicy& depth);

}  // namespace ildvs
