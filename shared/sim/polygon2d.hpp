// Plane polygons for silhouette boxes: the convex hull of projected points, its clipping to the image and the
// box of what is left. Pure 2-D geometry in pixel coordinates (u, v), no camera.
#pragma once

#include <optional>
#include <vector>

#include "core/box_features.hpp"
#include "core/types.hpp"

namespace ildvs::sim {

using Polygon2d = std::vector<Eigen::Vector2d>;

// Andrew's monotone chain: the convex hull, counter-clockwise in (u, v), without collinear points.
Polygon2d convex_hull(Polygon2d points);

// The part of a convex polygon inside the rectangle [0, width] × [0, height] (Sutherland–Hodgman).
Polygon2d clip_to_rectangle(const Polygon2d& convex, double width, double height);

// The axis-aligned box of the points; nullopt when there are none.
std::optional<Box> bounds(const Polygon2d& points);

// The smallest box holding both.
Box box_union(const Box& a, const Box& b);

}  // namespace ildvs::sim
