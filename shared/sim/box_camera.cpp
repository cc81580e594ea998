#include "sim/box_camera.hpp"

#include "core/box_features.hpp"

namespace ildvs::sim {

std::optional<CornerFeatures> observe_box(const PointScene& scene, const CameraIntrinsics& camera,
                                          const Pose& world_T_cam) {
  CornerFeatures projected;
  if (!project_scene(scene, camera, world_T_cam, projected)) return std::nullopt;
  Box box{projected[0], projected[1], projected[0], projected[1]};
  for (int i = 1; i < 4; ++i) {
    box.u_min = std::min(box.u_min, projected[2 * i]);
    box.u_max = std::max(box.u_max, projected[2 * i]);
    box.v_min = std::min(box.v_min, projected[2 * i + 1]);
    box.v_max = std::max(box.v_max, projected[2 * i + 1]);
  }
  box = square(box);
  if (!is_valid(box) || box.u_min < 0.0 || box.v_min < 0.0 || box.u_max > camera.width ||
      box.v_max > camera.height) {
    return std::nullopt;
  }
  return corner_features(box);
}

}  // namespace ildvs::sim
