#include "core/camera.hpp"

#include <cmath>

namespace ildvs {

bool is_valid(const CameraIntrinsics& c) {
  return std::isfinite(c.fx) && std::isfinite(c.fy) && std::isfinite(c.cx) && std::isfinite(c.cy) &&
         c.fx > 0.0 && c.fy > 0.0 && c.width > 0 && c.height > 0;
}

Eigen::Vector2d pixel_to_normalised(const CameraIntrinsics& c, const Eigen::Vector2d& px) {
  return {(px.x() - c.cx) / c.fx, (px.y() - c.cy) / c.fy};
}

Eigen::Vector2d normalised_to_pixel(const CameraIntrinsics& c, const Eigen::Vector2d& xy) {
  return {c.fx * xy.x() + c.cx, c.fy * xy.y() + c.cy};
}

std::optional<Eigen::Vector2d> project(const CameraIntrinsics& c, const Eigen::Vector3d& p,
                                       double min_depth) {
  if (!(p.z() > min_depth) || !p.allFinite()) return std::nullopt;
  return normalised_to_pixel(c, Eigen::Vector2d(p.x() / p.z(), p.y() / p.z()));
}

}  // namespace ildvs
