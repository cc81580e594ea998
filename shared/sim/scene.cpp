#include "sim/scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "core/frames.hpp"

namespace ildvs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Points per cylinder rim for its silhouette: the outline misses a rim's extreme by at most r·(1 − cos(π/n)),
// 3·10⁻⁴·r at 128 (0.02 px for a 4 cm radius 0.3 m from a 600 px camera).
constexpr int kRimSamples = 128;

// The object's projected vertices (a cylinder's rims sampled); false when one is not in front of the camera.
bool projected_outline(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam,
                       double min_depth, std::vector<Eigen::Vector2d>& out) {
  const Pose cam_T_object = compose(inverse(base_T_cam), base_T_object(scene));
  const SceneObject& o = scene.object;
  out.clear();
  const auto add = [&](const Eigen::Vector3d& p_object) {
    const auto px = project(camera, transform_point(cam_T_object, p_object), min_depth);
    if (px) out.push_back(*px);
    return px.has_value();
  };
  if (o.shape == ObjectShape::box) {
    const Eigen::Vector3d half(o.size_m.x() / 2, o.size_m.y() / 2, o.size_m.z());
    for (int i = 0; i < 8; ++i) {
      if (!add({(i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(), (i & 4) ? half.z() : 0.0}))
        return false;
    }
    return true;
  }
  const double r = o.size_m.x() / 2;
  for (int i = 0; i < kRimSamples; ++i) {
    const double a = 2.0 * kPi * i / kRimSamples;
    for (const double z : {0.0, o.size_m.z()}) {
      if (!add({r * std::cos(a), r * std::sin(a), z})) return false;
    }
  }
  return true;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain: the convex hull, counter-clockwise in (u, v).
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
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

// Sutherland–Hodgman against one half-plane a·x + b·y ≤ c.
std::vector<Eigen::Vector2d> clip(const std::vector<Eigen::Vector2d>& poly, double a, double b, double c) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& p = poly[i];
    const Eigen::Vector2d& q = poly[(i + 1) % poly.size()];
    const double dp = a * p.x() + b * p.y() - c, dq = a * q.x() + b * q.y() - c;
    if (dp <= 0) out.push_back(p);
    if ((dp < 0) != (dq < 0) && dp != dq) out.push_back(p + (q - p) * (dp / (dp - dq)));
  }
  return out;
}

std::optional<Box> bounds(const std::vector<Eigen::Vector2d>& points) {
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

}  // namespace

Pose base_T_object(const Scene& scene) {
  const SceneObject& o = scene.object;
  return {Eigen::Vector3d(o.position_m.x(), o.position_m.y(), scene.table.height_m),
          Eigen::Quaterniond(Eigen::AngleAxisd(o.yaw_rad, Eigen::Vector3d::UnitZ()))};
}

std::optional<Box> silhouette_box(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam,
                                  double min_depth_m) {
  std::vector<Eigen::Vector2d> outline;
  if (!projected_outline(scene, camera, base_T_cam, min_depth_m, outline)) return std::nullopt;
  return bounds(outline);
}

std::optional<Box> visible_box(const Scene& scene, const CameraIntrinsics& camera, const Pose& base_T_cam,
                               double min_depth_m) {
  std::vector<Eigen::Vector2d> outline;
  if (!projected_outline(scene, camera, base_T_cam, min_depth_m, outline)) return std::nullopt;
  std::vector<Eigen::Vector2d> poly = convex_hull(std::move(outline));
  poly = clip(poly, -1, 0, 0);  // u ≥ 0
  poly = clip(poly, 1, 0, camera.width);
  poly = clip(poly, 0, -1, 0);  // v ≥ 0
  poly = clip(poly, 0, 1, camera.height);
  const auto b = bounds(poly);
  if (!b || !(b->width() > 0.0 && b->height() > 0.0)) return std::nullopt;
  return b;
}

std::optional<Box> clip_to_image(const Box& b, const CameraIntrinsics& camera) {
  const Box c{std::clamp(b.u_min, 0.0, double(camera.width)), std::clamp(b.v_min, 0.0, double(camera.height)),
              std::clamp(b.u_max, 0.0, double(camera.width)),
              std::clamp(b.v_max, 0.0, double(camera.height))};
  if (!(c.width() > 0.0 && c.height() > 0.0)) return std::nullopt;
  return c;
}

std::optional<RayHit> intersect_object_local(const SceneObject& object, const Eigen::Vector3d& o,
                                             const Eigen::Vector3d& d) {
  if (object.shape == ObjectShape::box) {
    // Slab test: the ray is inside the box between the largest entry and the smallest exit parameter.
    const std::array<double, 3> lo{-object.size_m.x() / 2, -object.size_m.y() / 2, 0.0};
    const std::array<double, 3> hi{object.size_m.x() / 2, object.size_m.y() / 2, object.size_m.z()};
    double t_near = -std::numeric_limits<double>::infinity();
    double t_far = std::numeric_limits<double>::infinity();
    int axis = -1;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(d[i]) < 1e-15) {
        if (o[i] < lo[i] || o[i] > hi[i]) return std::nullopt;
        continue;
      }
      double t1 = (lo[i] - o[i]) / d[i];
      double t2 = (hi[i] - o[i]) / d[i];
      if (t1 > t2) std::swap(t1, t2);
      if (t1 > t_near) {
        t_near = t1;
        axis = i;
      }
      t_far = std::min(t_far, t2);
    }
    if (axis < 0 || t_near > t_far || t_near <= 0.0) return std::nullopt;
    RayHit hit{t_near, Eigen::Vector3d::Zero()};
    hit.normal[axis] = d[axis] > 0 ? -1.0 : 1.0;
    return hit;
  }
  // Cylinder x² + y² ≤ r², 0 ≤ z ≤ h: the nearest of the side and the two caps.
  const double r = object.size_m.x() / 2;
  const double h = object.size_m.z();
  std::optional<RayHit> best;
  const auto consider = [&](double t, const Eigen::Vector3d& n) {
    if (t > 0.0 && (!best || t < best->t)) best = RayHit{t, n};
  };
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-15) {
    const double b = 2.0 * (o.x() * d.x() + o.y() * d.y());
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / (2.0 * a);  // entry through the side
      const Eigen::Vector3d p = o + t * d;
      if (p.z() >= 0.0 && p.z() <= h) consider(t, Eigen::Vector3d(p.x() / r, p.y() / r, 0.0));
    }
  }
  if (std::abs(d.z()) > 1e-15) {
    for (const double z : {0.0, h}) {
      const double t = (z - o.z()) / d.z();
      const Eigen::Vector3d p = o + t * d;
      // A cap is entered only from outside: from above for the top, from below for the bottom.
      const bool entering = z == h ? d.z() < 0.0 : d.z() > 0.0;
      if (entering && p.x() * p.x() + p.y() * p.y() <= r * r)
        consider(t, Eigen::Vector3d(0.0, 0.0, z == h ? 1.0 : -1.0));
    }
  }
  if (best) {
    // A ray starting inside hits nothing (the camera is never inside the object in a sensible scene).
    const bool inside = o.x() * o.x() + o.y() * o.y() < r * r && o.z() > 0.0 && o.z() < h;
    if (inside) return std::nullopt;
  }
  return best;
}

}  // namespace ildvs::sim
