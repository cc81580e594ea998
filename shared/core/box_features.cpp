#include "core/box_features.hpp"

#include <algorithm>
#include <cmath>

namespace ildvs {

bool is_valid(const Box& b) {
  return std::isfinite(b.u_min) && std::isfinite(b.v_min) && std::isfinite(b.u_max) &&
         std::isfinite(b.v_max) && b.u_max > b.u_min && b.v_max > b.v_min;
}

Box square(const Box& b) {
  const double half = 0.5 * std::max(b.width(), b.height());
  const double uc = 0.5 * (b.u_min + b.u_max);
  const double vc = 0.5 * (b.v_min + b.v_max);
  return {uc - half, vc - half, uc + half, vc + half};
}

CornerFeatures corner_features(const Box& b) {
  CornerFeatures s;
  s << b.u_min, b.v_min,  // C1
      b.u_min, b.v_max,   // C2
      b.u_max, b.v_max,   // C3
      b.u_max, b.v_min;   // C4
  return s;
}

Box box_from_corners(const CornerFeatures& s) {
  return {s(0), s(1), s(4), s(5)};
}

NodeFeatures node_features(const Box& b, double w, double h) {
  return {100.0 * b.u_min / w, 100.0 * b.v_min / h, 100.0 * b.u_max / w, 100.0 * b.v_max / h};
}

}  // namespace ildvs
