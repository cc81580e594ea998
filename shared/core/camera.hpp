// Pinhole camera intrinsics and the pixel <-> normalised image-plane maps.
#pragma once

#include <optional>

#include "core/types.hpp"

namespace ildvs {

struct CameraIntrinsics {
  double fx = 0.0;  // focal lengths in pixels
  double fy = 0.0;
  double cx = 0.0;  // principal point in pixels
  double cy = 0.0;
  int width = 0;  // image size in pixels
  int height = 0;
};

// fx, fy > 0, finite principal point, positive image size.
bool is_valid(const CameraIntrinsics& camera);

Eigen::Vector2d pixel_to_normalised(const CameraIntrinsics& camera, const Eigen::Vector2d& pixel);
Eigen::Vector2d normalised_to_pixel(const CameraIntrinsics& camera, const Eigen::Vector2d& normalised);

// Pixel of a point given in the camera frame; nullopt when it is not in front of the camera (Z ≤ min_depth).
std::optional<Eigen::Vector2d> project(const CameraIntrinsics& camera, const Eigen::Vector3d& point_camera,
                                       double min_depth = 1e-6);

}  // namespace ildvs
