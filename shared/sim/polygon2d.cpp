#include "sim/polygon2d.hpp"

#include <algorithm>

namespace ildvs::sim {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Sutherland–Hodgman against one half-plane a·u + b·v ≤ c.
Polygon2d clip(const Polygon2d& poly, double a, double b, double c) {
  Polygon2d out;
  out.reserve(poly.size() + 2);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    const double dp = a * p.x() + b * p.y() - c, dq = a * q.x() + b * q.y() - c;
    if (dp <= 0) out.push_back(p);
    if ((dp < 0) != (dq < 0) && dp != dq) out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  return out;
}

}  // namespace

Polygon2d convex_hull(Polygon2d p) {
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  Polygon2d h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0)
      --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0)
      --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

Polygon2d clip_to_rectangle(const Polygon2d& convex, double width, double height) {
  Polygon2d poly = clip(convex, -1, 0, 0);  // u ≥ 0
  poly = clip(poly, 1, 0, width);
  poly = clip(poly, 0, -1, 0);  // v ≥ 0
  return clip(poly, 0, 1, height);
}

std::optional<Box> bounds(const Polygon2d& points) {
  if (points.empty()) return std::nullopt;
  Box b{points[0].x(), points[0].y(), points[0].x(), points[0].y()};
  for (const auto& p : points) {
    b.u_min = std::min(b.u_min, p.x());
    b.u_max = std::max(b.u_max, p.x());
    b.v_min = std::min(b.v_min, p.y());
    b.v_max = std::max(b.v_max, p.y());
  }
  return b;
}

Box box_union(const Box& a, const Box& b) {
  return {std::min(a.u_min, b.u_min), std::min(a.v_min, b.v_min), std::max(a.u_max, b.u_max),
          std::max(a.v_max, b.v_max)};
}

}  // namespace ildvs::sim
