// The simulated camera's image: the scene of sim/scene.hpp ray-cast at every pixel centre with Lambert
// shading, no anti-aliasing and no noise, so edges sit exactly where the geometry puts them (±0.5 px) and a
// detector's box can be checked against sim::silhouette_box. The perception process's `sim` frame source
// renders with it; it is kept apart from the pure ildvs_sim because it needs OpenCV.
#pragma once

#include <opencv2/core.hpp>

#include "sim/scene.hpp"

namespace ildvs::sim {

// Renders into `image` (BGR, 8 bits, camera.width × camera.height; reallocated only when its size or type
// differs). When `object_mask` is given it receives an 8-bit mask, 255 where the object is the first surface
// hit.
void render(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam, cv::Mat& image,
            cv::Mat* object_mask = nullptr);

}  // namespace ildvs::sim
