// intersect_object_local (sim/scene.hpp) with the object's constants computed once: a cup's radii and cone
// slope, its handle's planes. The renderer casts one ray per pixel of the object's region, so nothing per ray
// is recomputed that depends on the object only.
#pragma once

#include <optional>

#include "sim/cup_geometry.hpp"
#include "sim/scene.hpp"

namespace ildvs::sim {

class ObjectRayCaster {
 public:
  explicit ObjectRayCaster(const SceneObject& object);

  // The first hit of origin + t·direction (object frame), as intersect_object_local.
  std::optional<RayHit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) const;

 private:
  std::optional<RayHit> cup(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const;

  SceneObject object_;
  // A cup: outer radius r_bottom_ + slope_·z up to height_, the cavity's radius rim_ less, above floor_.
  double r_bottom_ = 0.0, r_top_ = 0.0, slope_ = 0.0, height_ = 0.0, rim_ = 0.0, floor_ = 0.0;
  double bound_radius_ = 0.0;  // of the vertical cylinder around every part
  std::optional<HandleSlab> handle_;
  Eigen::Vector3d handle_centre_ = Eigen::Vector3d::Zero();  // its vertices' mean
  double handle_radius_ = 0.0;                               // and the sphere about it holding them
};

}  // namespace ildvs::sim
