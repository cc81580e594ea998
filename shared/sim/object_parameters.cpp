#include "sim/object_parameters.hpp"

#include <algorithm>
#include <cmath>

#include "sim/cup_geometry.hpp"

namespace ildvs::sim {
namespace {

// The smallest extent the fit may give a body or a handle (m).
constexpr double kMinExtent = 2e-3;

bool has_handle(const SceneObject& o) {
  return o.shape == ObjectShape::cup && o.cup.handle.has_value();
}

}  // namespace

Eigen::Index object_parameter_count(const SceneObject& prior) {
  switch (prior.shape) {
    case ObjectShape::box:
      return 5;  // x, y, yaw, length, width
    case ObjectShape::cylinder:
      return 3;  // x, y, diameter
    case ObjectShape::cup:
      return has_handle(prior) ? 9 : 5;  // x, y, rim d, bottom d, height [, yaw, handle bottom, top, reach]
  }
  return 0;
}

void encode_object(const SceneObject& o, double* x) {
  x[0] = o.position_m.x();
  x[1] = o.position_m.y();
  switch (o.shape) {
    case ObjectShape::box:
      x[2] = o.yaw_rad;
      x[3] = o.size_m.x();
      x[4] = o.size_m.y();
      break;
    case ObjectShape::cylinder:
      x[2] = o.size_m.x();
      break;
    case ObjectShape::cup:
      x[2] = o.size_m.x();
      x[3] = o.cup.bottom_diameter_m;
      x[4] = o.size_m.z();
      if (has_handle(o)) {
        x[5] = o.yaw_rad;
        x[6] = o.cup.handle->bottom_m;
        x[7] = o.cup.handle->top_m;
        x[8] = o.cup.handle->reach_m;
      }
      break;
  }
}

SceneObject decode_object(const SceneObject& prior, const double* x) {
  SceneObject o = prior;
  o.position_m = Eigen::Vector2d(x[0], x[1]);
  switch (o.shape) {
    case ObjectShape::box:
      o.yaw_rad = x[2];
      o.size_m = Eigen::Vector3d(std::abs(x[3]), std::abs(x[4]), prior.size_m.z());
      break;
    case ObjectShape::cylinder:
      o.size_m = Eigen::Vector3d(std::abs(x[2]), std::abs(x[2]), prior.size_m.z());
      break;
    case ObjectShape::cup: {
      // The wall must fit inside both ends, the floor inside the height.
      const double narrowest = 2 * o.cup.rim_width_m + kMinExtent;
      const double rim = std::max(std::abs(x[2]), narrowest);
      const double height = std::max(std::abs(x[4]), o.cup.floor_m + kMinExtent);
      o.size_m = Eigen::Vector3d(rim, rim, height);
      o.cup.bottom_diameter_m = std::max(std::abs(x[3]), narrowest);
      if (has_handle(o)) {
        o.yaw_rad = x[5];
        CupHandle& k = *o.cup.handle;
        double lo = std::clamp(std::min(x[6], x[7]), 0.0, height),
               hi = std::clamp(std::max(x[6], x[7]), 0.0, height);
        if (hi - lo < kMinExtent) {
          hi = std::min(height, lo + kMinExtent);
          lo = hi - kMinExtent;
        }
        k.bottom_m = lo;
        k.top_m = hi;
        k.reach_m = std::max(std::abs(x[8]), 1e-3);
        k.thickness_m = std::min(prior.cup.handle->thickness_m, max_handle_thickness(o, k));
      }
      break;
    }
  }
  return o;
}

std::vector<std::string> object_parameter_names(const SceneObject& prior) {
  switch (prior.shape) {
    case ObjectShape::box:
      return {"position x m", "position y m", "yaw rad", "length m", "width m"};
    case ObjectShape::cylinder:
      return {"position x m", "position y m", "diameter m"};
    case ObjectShape::cup:
      if (has_handle(prior))
        return {"position x m",   "position y m",    "rim diameter m", "bottom diameter m", "height m",
                "handle yaw rad", "handle bottom m", "handle top m",   "handle reach m"};
      return {"position x m", "position y m", "rim diameter m", "bottom diameter m", "height m"};
  }
  return {};
}

}  // namespace ildvs::sim
