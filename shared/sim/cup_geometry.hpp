// The cup's handle as a convex slab (sim/scene.hpp, CupHandle): its vertices for the silhouette and its
// bounding planes for ray casting, from one description so the two cannot disagree. Internal to ildvs_sim.
#pragma once

#include <array>

#include "sim/scene.hpp"

namespace ildvs::sim {

// A convex polyhedron as the half-spaces normal·p ≤ offset (normals outward, unit) and its corners, in the
// cup's frame.
struct HandleSlab {
  std::array<Eigen::Vector3d, 8> vertices;
  std::array<Eigen::Vector3d, 6> normals;
  std::array<double, 6> offsets{};
};

// Inner face: the body's outer surface moved inwards by half the rim width (so it lies inside the wall);
// outer face: vertical, reach_m beyond the body's widest radius over the handle's height; top, bottom and the
// two sides (y = ±thickness/2) flat.
HandleSlab handle_slab(const SceneObject& cup, const CupHandle& handle);

// The thickest handle whose inner face's corners stay inside the body's outer surface (the narrower end of
// its height decides): √(4·r·w − w²) with r the outer radius there and w the rim width.
double max_handle_thickness(const SceneObject& cup, const CupHandle& handle);

}  // namespace ildvs::sim
