// Ray casting against the scene's objects in their own frames (sim/ray_caster.hpp): the per-pixel work of
// the renderer, so every shape is a few closed-form tests.
#include <array>
#include <cmath>
#include <limits>

#include "sim/ray_caster.hpp"

namespace ildvs::sim {
namespace {

constexpr double kTiny = 1e-15;

// The nearest hit so far.
struct Nearest {
  std::optional<RayHit> hit;
  void consider(double t, const Eigen::Vector3d& normal) {
    if (t > 0.0 && (!hit || t < hit->t)) hit = RayHit{t, normal};
  }
};

std::optional<RayHit> ray_box(const SceneObject& object, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  // Slab test: the ray is inside the box between the largest entry and the smallest exit parameter.
  const std::array<double, 3> lo{-object.size_m.x() / 2, -object.size_m.y() / 2, 0.0};
  const std::array<double, 3> hi{object.size_m.x() / 2, object.size_m.y() / 2, object.size_m.z()};
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  int axis = -1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < kTiny) {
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

std::optional<RayHit> ray_cylinder(const SceneObject& object, const Eigen::Vector3d& o,
                                   const Eigen::Vector3d& d) {
  // x² + y² ≤ r², 0 ≤ z ≤ h: the nearest of the side and the two caps.
  const double r = object.size_m.x() / 2;
  const double h = object.size_m.z();
  if (o.x() * o.x() + o.y() * o.y() < r * r && o.z() > 0.0 && o.z() < h) return std::nullopt;  // inside
  Nearest best;
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a > kTiny) {
    const double b = 2.0 * (o.x() * d.x() + o.y() * d.y());
    const double c = o.x() * o.x() + o.y() * o.y() - r * r;
    const double disc = b * b - 4.0 * a * c;
    if (disc >= 0.0) {
      const double t = (-b - std::sqrt(disc)) / (2.0 * a);  // entry through the side
      const Eigen::Vector3d p = o + t * d;
      if (p.z() >= 0.0 && p.z() <= h) best.consider(t, Eigen::Vector3d(p.x() / r, p.y() / r, 0.0));
    }
  }
  if (std::abs(d.z()) > kTiny) {
    for (const double z : {0.0, h}) {
      const double t = (z - o.z()) / d.z();
      const Eigen::Vector3d p = o + t * d;
      // A cap is entered only from outside: from above for the top, from below for the bottom.
      const bool entering = z == h ? d.z() < 0.0 : d.z() > 0.0;
      if (entering && p.x() * p.x() + p.y() * p.y() <= r * r)
        best.consider(t, Eigen::Vector3d(0.0, 0.0, z == h ? 1.0 : -1.0));
    }
  }
  return best.hit;
}

// The cone x² + y² = ρ(z)², ρ(z) = rho0 + slope·z, between z_lo and z_hi: its hits that enter (entering) or
// leave the solid ρ ≥ √(x² + y²), with the solid's outward normal.
template <typename Consider>
void cone_hits(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double rho0, double slope, double z_lo,
               double z_hi, bool entering, Consider&& consider) {
  const double rho_o = rho0 + slope * o.z();
  const double a = d.x() * d.x() + d.y() * d.y() - slope * slope * d.z() * d.z();
  const double b = 2.0 * (o.x() * d.x() + o.y() * d.y() - slope * rho_o * d.z());
  const double c = o.x() * o.x() + o.y() * o.y() - rho_o * rho_o;
  std::array<double, 2> roots{};
  int n = 0;
  if (std::abs(a) < kTiny) {
    if (std::abs(b) < kTiny) return;
    roots[n++] = -c / b;
  } else {
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) return;
    const double s = std::sqrt(disc);
    roots[n++] = (-b - s) / (2.0 * a);
    roots[n++] = (-b + s) / (2.0 * a);
  }
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = o + roots[i] * d;
    const double rho = rho0 + slope * p.z();
    if (p.z() < z_lo || p.z() > z_hi || rho <= 0.0) continue;
    const Eigen::Vector3d gradient(p.x(), p.y(), -slope * rho);  // outward from the solid, times ρ
    if ((d.dot(gradient) < 0.0) == entering) consider(roots[i], gradient.normalized());
  }
}

// The handle's slab (a convex polyhedron): entered through the last plane the ray crosses inwards.
std::optional<RayHit> ray_slab(const HandleSlab& s, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double t_enter = -std::numeric_limits<double>::infinity();
  double t_exit = std::numeric_limits<double>::infinity();
  int plane = -1;
  for (int i = 0; i < 6; ++i) {
    const double towards = s.normals[i].dot(d);
    const double room = s.offsets[i] - s.normals[i].dot(o);  // ≥ 0 on the inner side
    if (std::abs(towards) < kTiny) {
      if (room < 0.0) return std::nullopt;
      continue;
    }
    const double t = room / towards;
    if (towards < 0.0) {
      if (t > t_enter) {
        t_enter = t;
        plane = i;
      }
    } else {
      t_exit = std::min(t_exit, t);
    }
  }
  if (plane < 0 || t_enter > t_exit || t_enter <= 0.0) return std::nullopt;
  return RayHit{t_enter, s.normals[plane]};
}

}  // namespace

ObjectRayCaster::ObjectRayCaster(const SceneObject& object) : object_(object) {
  if (object.shape != ObjectShape::cup) return;
  height_ = object.size_m.z();
  r_bottom_ = object.cup.bottom_diameter_m / 2;
  r_top_ = object.size_m.x() / 2;
  slope_ = (r_top_ - r_bottom_) / height_;
  rim_ = object.cup.rim_width_m;
  floor_ = object.cup.floor_m;
  bound_radius_ = std::max(r_bottom_, r_top_);
  if (object.cup.handle) {
    handle_ = handle_slab(object, *object.cup.handle);
    handle_centre_ = Eigen::Vector3d::Zero();
    for (const auto& v : handle_->vertices)
      handle_centre_ += v / 8.0;
    for (const auto& v : handle_->vertices)
      handle_radius_ = std::max(handle_radius_, (v - handle_centre_).norm());
    bound_radius_ =
        std::max(bound_radius_, std::hypot(handle_->offsets[1], object.cup.handle->thickness_m / 2));
  }
}

std::optional<RayHit> ObjectRayCaster::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  switch (object_.shape) {
    case ObjectShape::box:
      return ray_box(object_, o, d);
    case ObjectShape::cylinder:
      return ray_cylinder(object_, o, d);
    case ObjectShape::cup:
      return cup(o, d);
  }
  return std::nullopt;
}

std::optional<RayHit> ObjectRayCaster::cup(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  const double h = height_, w = rim_, r_bottom = r_bottom_, r_top = r_top_, slope = slope_;
  const double rho_o = r_bottom + slope * o.z();
  if (o.z() > 0.0 && o.z() < h && o.x() * o.x() + o.y() * o.y() < rho_o * rho_o) return std::nullopt;
  // Seen from above the ray's closest approach to the axis: beyond every part's radius it misses them all
  // (the silhouette box the renderer casts in holds about a fifth of such rays).
  const double dxy2 = d.x() * d.x() + d.y() * d.y();
  if (dxy2 > kTiny) {
    const double cross = o.x() * d.y() - o.y() * d.x();
    if (cross * cross > bound_radius_ * bound_radius_ * dxy2) return std::nullopt;
  }

  Nearest best;
  const auto consider = [&best](double t, const Eigen::Vector3d& n) { best.consider(t, n); };
  cone_hits(o, d, r_bottom, slope, 0.0, h, true, consider);
  double opening_t = -1.0;
  if (d.z() > kTiny) {  // the bottom, from below
    const double t = -o.z() / d.z();
    const Eigen::Vector3d p = o + t * d;
    if (p.x() * p.x() + p.y() * p.y() <= r_bottom * r_bottom) best.consider(t, -Eigen::Vector3d::UnitZ());
  } else if (d.z() < -kTiny) {  // the top plane, from above: the rim, or into the opening
    const double t = (h - o.z()) / d.z();
    const Eigen::Vector3d p = o + t * d;
    const double r2 = p.x() * p.x() + p.y() * p.y();
    const double inner = r_top - w;
    if (t > 0.0 && r2 <= r_top * r_top) {
      if (r2 > inner * inner) {
        best.consider(t, Eigen::Vector3d::UnitZ());
      } else {
        opening_t = t;
      }
    }
  }
  if (handle_) {
    // Its bounding sphere first: most rays pass it, and the slab costs six divisions.
    const Eigen::Vector3d to_centre = handle_centre_ - o;
    const double along = to_centre.dot(d);
    if (to_centre.squaredNorm() * d.squaredNorm() - along * along <=
        handle_radius_ * handle_radius_ * d.squaredNorm()) {
      if (const auto hit = ray_slab(*handle_, o, d)) best.consider(hit->t, hit->normal);
    }
  }
  if (opening_t > 0.0 && (!best.hit || opening_t < best.hit->t)) {
    // Through the opening: the ray is inside the cavity (the outer cone moved in by w, above the floor)
    // and meets its wall or its floor where it leaves it; those surfaces face the axis and up.
    Nearest inside;
    cone_hits(o, d, r_bottom - w, slope, floor_, h, false, [&](double t, const Eigen::Vector3d& n) {
      if (t > opening_t) inside.consider(t, -n);
    });
    const double t_floor = (floor_ - o.z()) / d.z();
    const Eigen::Vector3d p = o + t_floor * d;
    const double r_floor = r_bottom - w + slope * floor_;
    if (p.x() * p.x() + p.y() * p.y() <= r_floor * r_floor)
      inside.consider(t_floor, Eigen::Vector3d::UnitZ());
    // Numerically the ray may graze the wall past the rim without a root: the rim's inner edge then.
    return inside.hit ? inside.hit : RayHit{opening_t, Eigen::Vector3d::UnitZ()};
  }
  return best.hit;
}

std::optional<RayHit> intersect_object_local(const SceneObject& object, const Eigen::Vector3d& o,
                                             const Eigen::Vector3d& d) {
  return ObjectRayCaster(object).intersect(o, d);
}

}  // namespace ildvs::sim
