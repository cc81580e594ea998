#include "sim/cup_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace ildvs::sim {

HandleSlab handle_slab(const SceneObject& cup, const CupHandle& k) {
  const double w = cup.cup.rim_width_m;
  const double r0 = cup_outer_radius(cup, k.bottom_m), r1 = cup_outer_radius(cup, k.top_m);
  const double x_out = std::max(r0, r1) + k.reach_m;
  const double half = k.thickness_m / 2;
  HandleSlab s;
  int i = 0;
  for (const double z : {k.bottom_m, k.top_m}) {
    const double x_in = cup_outer_radius(cup, z) - w / 2;
    for (const double y : {-half, half}) {
      s.vertices[i++] = Eigen::Vector3d(x_in, y, z);
      s.vertices[i++] = Eigen::Vector3d(x_out, y, z);
    }
  }
  // Inner face x ≥ x_in(z) = (r_b − w/2) + slope·z, i.e. −x + slope·z ≤ −(r_b − w/2).
  const double slope = (cup.size_m.x() - cup.cup.bottom_diameter_m) / 2 / cup.size_m.z();
  const Eigen::Vector3d inner(-1.0, 0.0, slope);
  const double n = inner.norm();
  s.normals = {inner / n,
               Eigen::Vector3d::UnitX(),
               Eigen::Vector3d::UnitY(),
               -Eigen::Vector3d::UnitY(),
               Eigen::Vector3d::UnitZ(),
               -Eigen::Vector3d::UnitZ()};
  s.offsets = {-(cup.cup.bottom_diameter_m / 2 - w / 2) / n, x_out, half, half, k.top_m, -k.bottom_m};
  return s;
}

double max_handle_thickness(const SceneObject& cup, const CupHandle& k) {
  const double r = std::min(cup_outer_radius(cup, k.bottom_m), cup_outer_radius(cup, k.top_m));
  const double w = cup.cup.rim_width_m;
  return std::sqrt(std::max(0.0, 4 * r * w - w * w));
}

}  // namespace ildvs::sim
