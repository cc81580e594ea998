// What an object detector would report for a point scene: the axis-aligned bounding box of the projected
// points, squared (docs/design.md §3.1), as the corner features C1..C4. Lets tests and the scripted
// perception publisher close the loop with boxes exactly like the real pipeline's, also when the camera is
// rotated about its optical axis.
#pragma once

#include <optional>

#include "sim/point_servo.hpp"

namespace ildvs::sim {

// nullopt when a point is behind the camera or the box leaves the image.
std::optional<CornerFeatures> observe_box(const PointScene& scene, const CameraIntrinsics& camera,
                                          const Pose& world_T_cam);

}  // namespace ildvs::sim
